// The proven orbit: the ladder climbs until every step is decided with 17 correct digits, and
// its enclosures contain a 150-digit MPFR orbit of the same decimals (to that orbit's own accuracy).
#include "chatter/analysis/proven_orbit.hpp"

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"

namespace chatter {
namespace {

decimal_parameter value(const char* text) { return {text, text, 0, 1}; }

proven_orbit_request chaotic(std::int64_t n, int max_digits) {
  proven_orbit_request q;
  q.kappa = value("1.8");
  q.r = value("0.8");
  q.tau = value("0");
  q.w = value("1");
  q.impacts = n;
  q.max_digits = max_digits;
  return q;
}

TEST(ProvenOrbit, EnclosesAHighPrecisionOrbitOfTheSameDecimals) {
  const proven_orbit p = compute_proven_orbit(chaotic(120, 20000));
  ASSERT_TRUE(p.proven) << p.reason;
  ASSERT_EQ(p.steps.size(), 120U);
  const precision_scope<mpfr_dynamic> reference_digits(150);
  const impact_map<mpfr_dynamic> m{parameters<mpfr_dynamic>(mpfr_dynamic("1.8"), mpfr_dynamic("0.8"))};
  const zeno_map<mpfr_dynamic> z(m, zeno_policy::resolve);
  impact_state<mpfr_dynamic> y{mpfr_dynamic(0), mpfr_dynamic(1)};
  const precision_scope<ball> scope(160);
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    y = z(y).state;
    if (p.steps[i].what == event::accumulation) break;  // mpfr's tail is an estimate, not a reference
    // The reference's own error, 140 digits and a few ulps of its 150, widens it to 1e-137.
    const ball slack(1e-137);
    EXPECT_TRUE(contains_zero(widen(p.steps[i].state.tau - ball::from_decimal(y.tau.str(140)), slack * 1000))) << i;
    EXPECT_TRUE(contains_zero(widen(p.steps[i].state.w - ball::from_decimal(y.w.str(140)), slack))) << i;
    EXPECT_GE(accuracy_bits(p.steps[i].state.tau), 57) << i;
  }
}

TEST(ProvenOrbit, ACeilingTooLowIsNotProven) {
  const proven_orbit p = compute_proven_orbit(chaotic(120, 30));
  EXPECT_FALSE(p.proven);
  EXPECT_EQ(p.digits, 30);
  EXPECT_FALSE(p.reason.empty());
}

}  // namespace
}  // namespace chatter
