#include "chatter/roots/bisection.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "chatter/ball.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

// The side of x relative to sqrt(2): x^2 < 2 belongs with lo.
bracket_side side_of_sqrt2(double x) { return x * x < 2 ? bracket_side::lo : bracket_side::hi; }

TEST(Bisection, NarrowsTheBracketToTheTolerance) {
  const tolerance<double> tol(30);
  const bisection_result<double> b = bisect(side_of_sqrt2, 0.0, 4.0, tol);
  EXPECT_EQ(b.reason, root_stop::bracketed);
  EXPECT_TRUE(b.converged());
  EXPECT_LT(b.lo, std::sqrt(2.0));
  EXPECT_GT(b.hi, std::sqrt(2.0));
  EXPECT_LE(b.hi - b.lo, std::ldexp(b.hi, -30));
  // Each halving gains one bit: from a relative width of 1 to 2^-30 in 30 or 31 of them.
  EXPECT_GE(b.evaluations, 30);
  EXPECT_LE(b.evaluations, 32);
}

TEST(Bisection, EndsAtTheTypesResolutionWhenAskedForMore) {
  const bisection_result<double> b = bisect(side_of_sqrt2, 1.0, 2.0, tolerance<double>(60));
  EXPECT_EQ(b.reason, root_stop::resolution);
  EXPECT_TRUE(b.converged());
  EXPECT_EQ(std::nextafter(b.lo, 2.0), b.hi);  // adjacent doubles around sqrt(2)
  EXPECT_LT(b.lo * b.lo, 2.0);
  EXPECT_GE(b.hi * b.hi, 2.0);
}

TEST(Bisection, AnUndecidedPointEndsItWithTheLastDecidedBracket) {
  // The predicate cannot tell within 1e-6 of the root: the bracket stays one it decided.
  const double root = std::sqrt(2.0);
  auto blurred = [&](double x) {
    if (std::abs(x - root) < 1e-6) return bracket_side::undecided;
    return side_of_sqrt2(x);
  };
  const bisection_result<double> b = bisect(blurred, 0.0, 4.0, tolerance<double>(50));
  EXPECT_EQ(b.reason, root_stop::undecided);
  EXPECT_FALSE(b.converged());
  EXPECT_LT(b.lo, root);
  EXPECT_GT(b.hi, root);
  EXPECT_GT(b.hi - b.lo, 1e-6);  // decided ends only
  EXPECT_EQ(blurred(b.lo), bracket_side::lo);
  EXPECT_EQ(blurred(b.hi), bracket_side::hi);
}

TEST(Bisection, ASpentBudgetIsNotConvergence) {
  const bisection_result<double> b = bisect(side_of_sqrt2, 0.0, 4.0, tolerance<double>(40), {.max_evaluations = 10});
  EXPECT_EQ(b.reason, root_stop::budget);
  EXPECT_FALSE(b.converged());
  EXPECT_EQ(b.evaluations, 10);
  EXPECT_LT(b.lo, std::sqrt(2.0));
  EXPECT_GT(b.hi, std::sqrt(2.0));
  EXPECT_NEAR(b.hi - b.lo, 4.0 / 1024, 1e-15);
}

TEST(Bisection, GeometricHalvingReachesTinyRootsInFewSteps) {
  // A root at 1e-280 in [1e-300, 1]: arithmetic halving needs about 900 steps to get down
  // there, geometric halving about 10 to find its decade and 60 more for the bits.
  auto side = [](double x) { return x < 1e-280 ? bracket_side::lo : bracket_side::hi; };
  const bisection_result<double> g =
      bisect(side, 1e-300, 1.0, tolerance<double>(40), {.midpoint = bisection_midpoint::geometric});
  EXPECT_EQ(g.reason, root_stop::bracketed);
  EXPECT_NEAR(g.lo / 1e-280, 1.0, 1e-11);
  EXPECT_LT(g.evaluations, 80);
  const bisection_result<double> a = bisect(side, 1e-300, 1.0, tolerance<double>(40));
  EXPECT_EQ(a.reason, root_stop::budget);  // 224 evaluations do not get it there
}

TEST(Bisection, ReportsItsProgressUpToAboutOne) {
  std::vector<double> seen;
  bisect(side_of_sqrt2, 1.0, 2.0, tolerance<double>(40), {.progress = [&](double f) { seen.push_back(f); }});
  ASSERT_GE(seen.size(), 40U);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]);
  EXPECT_GT(seen.back(), 0.95);
  EXPECT_LE(seen.back(), 1.05);
}

TEST(Bisection, OnBallsTheEndsAreExactPoints) {
  const precision_scope<ball> scope(30U);
  auto side = [](const ball& x) {
    if (certainly_less(ball(x * x), ball(2))) return bracket_side::lo;
    if (certainly_greater(ball(x * x), ball(2))) return bracket_side::hi;
    return bracket_side::undecided;
  };
  const bisection_result<ball> b = bisect(side, ball(1), ball(2), tolerance<ball>(60));
  EXPECT_EQ(b.reason, root_stop::bracketed);
  EXPECT_EQ(radius(b.lo), ball(0));
  EXPECT_EQ(radius(b.hi), ball(0));
  EXPECT_TRUE(certainly_less(ball(b.lo * b.lo), ball(2)));
  EXPECT_TRUE(certainly_greater(ball(b.hi * b.hi), ball(2)));
}

}  // namespace
}  // namespace chatter
