// kappa_hat enclosed on balls: both ends of the bracket are proven, its width is what was asked,
// and it contains the 60-digit MPFR bisection's value.
#include "chatter/analysis/proven_threshold.hpp"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

namespace chatter {
namespace {

// Provenance: threshold --r 0.8 --precision mpfr:60 (docs/results.md), the bisection at 60 digits.
constexpr const char* kappa_hat_08_mpfr60 = "1.223468994140440763106224468806777830069978684047143";

TEST(ProvenThreshold, EnclosesKappaHatAtR08BelowTenToTheMinus30) {
  const proven_threshold t = proven_kappa_hat({"0.8", "0.8", 0, 1}, 31, 20000);
  ASSERT_TRUE(t.proven);
  const precision_scope<ball> scope(100);
  EXPECT_TRUE(certainly_less(ball(t.above - t.below), ball::from_decimal("1e-30")));
  const ball reference = ball::from_decimal(kappa_hat_08_mpfr60);
  EXPECT_TRUE(certainly_less(t.below, reference));
  EXPECT_TRUE(certainly_greater(t.above, reference));
  // The ends are proven sides of the predicate at the precision that decided them.
  const precision_scope<ball> deciding(static_cast<unsigned>(t.digits));
  EXPECT_EQ(detachment_side(t.below, ball::from_decimal("0.8")), threshold_side::below);
  EXPECT_EQ(detachment_side(t.above, ball::from_decimal("0.8")), threshold_side::above);
}

TEST(ProvenThreshold, ACeilingTooLowLeavesTheBracketUnproven) {
  // 25 digits asked with at most 45 working digits: the decisions next to kappa_hat need more.
  const proven_threshold t = proven_kappa_hat({"0.8", "0.8", 0, 1}, 25, 45);
  EXPECT_FALSE(t.proven);
  const precision_scope<ball> scope(60);
  EXPECT_TRUE(certainly_less(t.below, t.above));
  EXPECT_TRUE(certainly_less(t.below, ball::from_decimal(kappa_hat_08_mpfr60)));
  EXPECT_TRUE(certainly_greater(t.above, ball::from_decimal(kappa_hat_08_mpfr60)));
}

TEST(ProvenThreshold, TheSweepGivesEachRsOwnResult) {
  const std::vector<decimal_parameter> r{{"0.6", "0.6", 0, 1}, {"0.9", "0.9", 0, 1}};
  std::vector<std::int64_t> done;
  const std::vector<proven_threshold> sweep =
      proven_kappa_hat_sweep(r, 12, 200, 2, [&](std::int64_t d, std::int64_t total) {
        EXPECT_EQ(total, 2);
        done.push_back(d);
      });
  ASSERT_EQ(sweep.size(), 2U);
  EXPECT_EQ(done, (std::vector<std::int64_t>{1, 2}));
  for (std::size_t i = 0; i < r.size(); ++i) {
    const proven_threshold one = proven_kappa_hat(r[i], 12, 200);
    EXPECT_TRUE(sweep[i].proven);
    EXPECT_EQ(sweep[i].below, one.below) << i;  // exact points: equal as points
    EXPECT_EQ(sweep[i].above, one.above) << i;
  }
}

}  // namespace
}  // namespace chatter
