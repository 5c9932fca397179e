// The impact map over balls: its enclosures contain the 50-digit MPFR map's values on random and
// near-grazing states, the radii grow along a chaotic orbit as its digits are lost, and a step
// that the balls cannot decide says so instead of guessing.
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "chatter/chatter.hpp"

namespace chatter {
namespace {

// The mpfr50 value as a ball at 60 digits: its own rounding is below 1e-48 of the value.
ball reference(const mpfr50& x) {
  const precision_scope<ball> scope(60);
  return widen(ball::from_decimal(x.str(55)), ball(1e-48) * (1 + abs(ball::from_decimal(x.str(20)))));
}

bool encloses(const ball& enclosure, const mpfr50& x) {
  const ball ref = reference(x);
  const precision_scope<ball> scope(60);
  // The enclosure must meet the reference ball (which is far narrower than it).
  return contains_zero(enclosure - ref);
}

TEST(ImpactMapBall, EnclosesTheMpfrValuesOnRandomStates) {
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> phase(0.0, 1.0), velocity(0.0, 3.0);
  int checked = 0;
  // kappa <= 1: a flight is one concave piece, which ends at the flight's bound itself (that the
  // balls could not tell from itself: every such step was undecided).
  for (double kappa : {0.6, 0.95, 1.1, 1.4, 1.8, 2.5}) {
    const impact_map<mpfr50> m50{parameters<mpfr50>(kappa, 0.8)};
    for (int i = 0; i < 40; ++i) {
      const double tau = phase(rng), w = velocity(rng);
      const precision_scope<ball> scope(40);
      const impact_map<ball> mb{parameters<ball>(ball(kappa), ball(0.8))};
      for (direction d : {direction::forward, direction::backward}) {
        const step_result<ball> b = mb.step({ball(tau), ball(w)}, d);
        const step_result<mpfr50> ref = m50.step({mpfr50(tau), mpfr50(w)}, d);
        if (b.what == event::undecided) continue;  // a grazing flight may be undecided, never wrong
        EXPECT_EQ(b.what, ref.what) << kappa << " " << tau << " " << w;
        EXPECT_TRUE(encloses(b.state.tau, ref.state.tau))
            << kappa << " " << tau << " " << w << " " << to_decimal(b.state.tau, 40);
        EXPECT_TRUE(encloses(b.state.w, ref.state.w))
            << kappa << " " << tau << " " << w << " " << to_decimal(b.state.w, 40);
        EXPECT_LT(static_cast<double>(radius(b.state.tau)), 1e-35);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 450);
}

// Near the grazing set B^1 of the double map (kappa = 1.8: from the grazing state P^-1(1.75, 0)),
// 1e-9 above and below in w: the two sides land differently, and each enclosure holds its side.
TEST(ImpactMapBall, EnclosesBothSidesOfAGrazingImpact) {
  const impact_map<mpfr50> m50{parameters<mpfr50>(1.8, 0.8)};
  const step_result<mpfr50> graze = m50.backward({mpfr50(1.75), mpfr50(0)});  // its landing is (1.75, 0)
  const double tau = static_cast<double>(graze.state.tau), w = static_cast<double>(graze.state.w);
  int enclosed = 0;
  for (double dw : {-1e-9, 1e-9}) {
    const step_result<mpfr50> ref = m50.forward({mpfr50(tau), mpfr50(w + dw)});
    const precision_scope<ball> scope(40);
    const impact_map<ball> mb{parameters<ball>(ball(1.8), ball(0.8))};
    const step_result<ball> b = mb.forward({ball(tau), ball(w + dw)});
    ASSERT_NE(b.what, event::undecided) << dw;
    EXPECT_TRUE(encloses(b.state.tau, ref.state.tau)) << dw;
    EXPECT_TRUE(encloses(b.state.w, ref.state.w)) << dw;
    ++enclosed;
  }
  EXPECT_EQ(enclosed, 2);
}

// Along the chaotic orbit from (0, 1) at kappa = 1.8 the radius grows roughly geometrically
// (digits are lost at every impact), and the orbit ends undecided once nothing is left, never
// with a wrong enclosure.
TEST(ImpactMapBall, RadiiGrowAlongAChaoticOrbitUntilUndecided) {
  const precision_scope<ball> scope(50);
  const impact_map<ball> mb{parameters<ball>(ball::from_decimal("1.8"), ball::from_decimal("0.8"))};
  const precision_scope<mpfr_dynamic> reference_digits(120);
  const impact_map<mpfr_dynamic> reference_map{parameters<mpfr_dynamic>(mpfr_dynamic("1.8"), mpfr_dynamic("0.8"))};
  impact_state<ball> x{ball(0), ball(1)};
  impact_state<mpfr_dynamic> y{mpfr_dynamic(0), mpfr_dynamic(1)};
  long first_accuracy = 0, last_accuracy = 0;
  int n = 0;
  for (; n < 1000; ++n) {
    const step_result<ball> s = mb.forward(x);
    if (s.what == event::undecided) break;
    y = reference_map.forward(y).state;
    x = s.state;
    if (n == 0) first_accuracy = accuracy_bits(x.tau);
    last_accuracy = accuracy_bits(x.tau);
    const precision_scope<ball> wide(120);
    ASSERT_TRUE(contains(widen(x.tau, ball(1e-100)), ball::from_decimal(y.tau.str(110)))) << n;
  }
  EXPECT_GT(n, 40);    // 50 digits carry the orbit for dozens of impacts ...
  EXPECT_LT(n, 1000);  // ... and then the balls say undecided
  EXPECT_GT(first_accuracy - last_accuracy, 100);
}

}  // namespace
}  // namespace chatter
