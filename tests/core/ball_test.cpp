// The ball real type: enclosures, three-valued decisions, and the conversions the map relies on.
#include "chatter/ball.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/real_types.hpp"

namespace chatter {
namespace {

TEST(Ball, DecimalsAreEnclosedNotRounded) {
  const precision_scope<ball> scope(30);
  const ball r = ball::from_decimal("0.8");
  // 0.8 is not a binary number: its enclosure has a radius and excludes the double nearest 0.8.
  EXPECT_FALSE(contains_zero(radius(r)));
  EXPECT_FALSE(contains(r, ball(0.8)));
  EXPECT_TRUE(contains(r, ball::from_decimal("0.8")));
  EXPECT_LT(static_cast<double>(radius(r)), 1e-30);
}

TEST(Ball, ComparisonsDecideOrThrowUndecided) {
  const precision_scope<ball> scope(30);
  const ball a = ball::from_decimal("0.1");
  const ball b = ball::from_decimal("0.2");
  EXPECT_TRUE(a < b);
  EXPECT_FALSE(b < a);
  EXPECT_TRUE(b >= a);
  const ball third = ball(1) / 3;
  const ball also_third = ball::from_decimal("0.33333333333333333333333333333333333333333");
  EXPECT_THROW((void)(third < also_third), undecided);  // overlapping enclosures
  EXPECT_EQ(decide_less(third, also_third), decision::undecided);
  EXPECT_FALSE(certainly_less(third, also_third));
  EXPECT_FALSE(certainly_greater(third, also_third));
  EXPECT_TRUE(ball(0) == ball(0));  // exact points
  EXPECT_THROW((void)(third == also_third), undecided);
}

TEST(Ball, FloorIsADecision) {
  const precision_scope<ball> scope(30);
  EXPECT_EQ(static_cast<long>(floor(ball::from_decimal("2.5"))), 2);
  EXPECT_EQ(static_cast<long>(ceil(ball::from_decimal("2.5"))), 3);
  const ball near_three = widen(ball(3), ball(1e-40));
  EXPECT_THROW((void)floor(near_three), undecided);
}

TEST(Ball, DoublesBelowAndAboveEnclose) {
  const precision_scope<ball> scope(50);
  const ball third = ball(1) / 3;
  const double lo = lower_double(third), hi = upper_double(third);
  EXPECT_TRUE(certainly_less(ball(lo), third));
  EXPECT_TRUE(certainly_greater(ball(hi), third));
  EXPECT_EQ(std::nextafter(lo, 1.0), hi);   // the two doubles next to 1/3
  EXPECT_EQ(lower_double(ball(0.5)), 0.5);  // an exact double is its own bound
  EXPECT_EQ(upper_double(ball(0.5)), 0.5);
  const ball wide = widen(ball(1), ball(0.25));  // [0.75, 1.25]
  EXPECT_LE(lower_double(wide), 0.75);
  EXPECT_GE(upper_double(wide), 1.25);
}

TEST(Ball, FunctionsEncloseTheirValues) {
  const precision_scope<ball> scope(50);
  ball s;
  ball c;
  sin_cos_pi(ball(1) / 6, s, c);  // sin(pi/6) = 1/2, cos = sqrt(3)/2: closed forms
  EXPECT_TRUE(contains(s, ball(0.5)));
  EXPECT_TRUE(contains(widen(c, ball(0)), sqrt(ball(3)) / 2) || contains(sqrt(ball(3)) / 2, c) ||
              certainly_less(abs(c - sqrt(ball(3)) / 2), ball(1e-45)));
  EXPECT_TRUE(contains(two_pi<ball>() / 2, pi<ball>()));
  EXPECT_LT(static_cast<double>(epsilon<ball>()), 1e-49);
}

TEST(Ball, PrecisionIsPerThreadAndScoped) {
  const int before = precision_bits<ball>();
  {
    const precision_scope<ball> scope(1000);
    EXPECT_GT(precision_bits<ball>(), 3300);
  }
  EXPECT_EQ(precision_bits<ball>(), before);
}

}  // namespace
}  // namespace chatter
