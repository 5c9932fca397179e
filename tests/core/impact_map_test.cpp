#include "chatter/impact_map.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "chatter/iterate.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

struct system_case {
  double kappa;
  double r;
};
const system_case systems[] = {{0.5, 0.8}, {1.1, 0.8}, {1.225, 0.8}, {1.8, 0.8}, {3.0, 0.5}, {1.4, 0.95}, {2.2, 0.3}};

std::vector<impact_state<double>> random_states(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<impact_state<double>> xs;
  for (int i = 0; i < n; ++i) xs.push_back({10 * u(rng) - 5, 5 * u(rng)});
  return xs;
}

TEST(ImpactMap, BackwardUndoesForward) {
  for (const system_case& c : systems) {
    const impact_map<double> map(parameters<double>(c.kappa, c.r));
    int checked = 0;
    for (const impact_state<double>& x : random_states(3000, 1)) {
      const step_result<double> f = map.forward(x);
      ASSERT_EQ(f.what == event::stick || f.what == event::rest, false);
      // A landing with w' << 1 is ill-conditioned (dw'/dtau ~ 1/w'): the round trip
      // then loses digits in proportion; the precision tests cover those states.
      if (f.state.w < 1e-3) continue;
      const step_result<double> b = map.backward(f.state);
      EXPECT_NEAR(b.state.tau, x.tau, 1e-12) << c.kappa << " " << x.tau << " " << x.w;
      EXPECT_NEAR(b.state.w, x.w, 1e-12 * std::max(1.0, x.w)) << c.kappa << " " << x.tau << " " << x.w;
      ++checked;
    }
    EXPECT_GT(checked, 2900);
  }
}

TEST(ImpactMap, ForwardUndoesBackward) {
  for (const system_case& c : systems) {
    const impact_map<double> map(parameters<double>(c.kappa, c.r));
    for (const impact_state<double>& x : random_states(2000, 2)) {
      const step_result<double> b = map.backward(x);
      if (b.state.w < 1e-3 || x.w < 1e-3) continue;
      const step_result<double> f = map.forward(b.state);
      EXPECT_NEAR(f.state.tau, x.tau, 1e-12) << c.kappa << " " << x.tau << " " << x.w;
      EXPECT_NEAR(f.state.w, x.w, 1e-12 * std::max(1.0, x.w));
    }
  }
}

TEST(ImpactMap, NoPenetrationInsideAnyFlight) {
  // The gap, evaluated in 50 digits from the paper's eq. (16) at 400 times inside
  // each computed flight, is never below the table.
  const mpfr50 pi = boost::math::constants::pi<mpfr50>();
  for (const system_case& c : systems) {
    const impact_map<double> map(parameters<double>(c.kappa, c.r));
    const mpfr50 k(c.kappa);
    for (const impact_state<double>& x : random_states(60, 3)) {
      const step_result<double> f = map.forward(x);
      const mpfr50 t0(x.tau), w0(x.w);
      for (int j = 1; j < 400; ++j) {
        const mpfr50 s = mpfr50(f.flight_time) * j / 400;
        const mpfr50 gap =
            w0 * s - s * s +
            k / (2 * pi * pi) * (sin(2 * pi * (t0 + s)) - sin(2 * pi * t0) - 2 * pi * s * cos(2 * pi * t0));
        EXPECT_GT(gap, mpfr50(-64 * eps)) << c.kappa << " " << x.tau << " " << x.w << " s=" << s;
      }
    }
  }
}

TEST(ImpactMap, PeriodOneOrbitsAreFixedPoints) {
  // Integer flight time n: w* = 2 r n / (1 + r), cos(2 pi tau*) = -n pi (1 - r) / (kappa (1 + r)).
  // Such a state is a fixed point of P (mod 1) whenever its flight stays above the
  // table before s = n; that is checked independently on a grid.
  int fixed_points = 0;
  for (double r : {0.5, 0.8}) {
    for (int n = 1; n <= 3; ++n) {
      for (double kappa : {0.4, 0.9, 1.2, 1.6, 2.5, 4.0, 8.0}) {
        const double cosine = -n * M_PI * (1 - r) / (kappa * (1 + r));
        if (std::abs(cosine) > 1) continue;
        const impact_map<double> map(parameters<double>(kappa, r));
        const double w = 2 * r * n / (1 + r);
        for (double sign : {-1.0, 1.0}) {
          double tau = sign * std::acos(cosine) / (2 * M_PI);
          if (tau < 0) tau += 1;
          const flight_constants<double> k(kappa);
          const flight<double> f(k, w, std::sin(2 * M_PI * tau), std::cos(2 * M_PI * tau));
          bool above = true;
          for (int j = 1; j < 4000 && above; ++j) above = f.at(n * j / 4000.0).gap > 0;
          if (!above) continue;
          const step_result<double> s = map.forward({tau, w});
          EXPECT_NEAR(s.state.tau, tau + n, 1e-13) << "n=" << n << " kappa=" << kappa << " r=" << r;
          EXPECT_NEAR(s.state.w, w, 1e-13) << "n=" << n << " kappa=" << kappa << " r=" << r;
          ++fixed_points;
        }
      }
    }
  }
  EXPECT_GE(fixed_points, 20);
}

TEST(ImpactMap, TinyVelocitiesFlyForWOverC) {
  // As w -> 0 the flight time is w / c(tau) + O(w^2); at w = 1e-300 that is exact
  // in double. The reference for every w is the 50-digit map.
  for (double kappa : {0.5, 1.1, 1.8}) {
    const impact_map<double> map(parameters<double>(kappa, 0.8));
    const impact_map<mpfr50> ref(parameters<mpfr50>(mpfr50(kappa), mpfr50("0.8")));
    for (double tau : {0.05, 0.3, 0.45, 0.99}) {
      const double c = phase_function(kappa, tau);
      if (c <= 0) continue;
      for (int e = 0; e <= 300; ++e) {
        const double w = std::pow(10.0, -e);
        const step_result<double> s = map.forward({tau, w});
        const step_result<mpfr50> exact = ref.forward({mpfr50(tau), mpfr50(w)});
        const double rel = static_cast<double>(abs((mpfr50(s.flight_time) - exact.flight_time) / exact.flight_time));
        EXPECT_LT(rel, 1e-12) << "kappa=" << kappa << " tau=" << tau << " w=" << w;
        if (e >= 20) {
          EXPECT_NEAR(s.flight_time / (w / c), 1.0, 16 * eps);
          EXPECT_NEAR(s.state.w / w, 0.8, 16 * eps);  // w_next = r w + O(w^2)
        }
      }
    }
  }
}

TEST(ImpactMap, TableAtRestBouncesLikeAParabola) {
  // kappa = 0: flight time w, next velocity r w (closed form).
  const impact_map<double> map(parameters<double>(0.0, 0.6));
  const step_result<double> s = map.forward({0.3, 2.0});
  EXPECT_NEAR(s.flight_time, 2.0, 4 * eps);
  EXPECT_NEAR(s.state.w, 1.2, 4 * eps);
  EXPECT_EQ(s.what, event::flight);
}

TEST(ImpactMap, StickRuleLiftsOffAtTheNextDetachment) {
  const double kappa = 1.4;
  const impact_map<double> map(parameters<double>(kappa, 0.8));
  const double tau_d = map.phases().tau_d;
  const step_result<double> from_d = map.forward({tau_d + 3, 0.0});
  EXPECT_EQ(from_d.what, event::flight);  // D itself lifts off at once
  for (double tau : {3.1, 3.4, 2.95, map.phases().tau_a + 2}) {
    const step_result<double> s = map.forward({tau, 0.0});
    EXPECT_EQ(s.what, event::stick) << tau;
    EXPECT_NEAR(s.state.tau - s.flight_time, tau_d + 3, 4 * eps * 4) << tau;
    EXPECT_NEAR(s.state.tau, from_d.state.tau, 8 * eps * 4);
    EXPECT_NEAR(s.state.w, from_d.state.w, 8 * eps);
  }
}

TEST(ImpactMap, RestingBallAtKappaAtMostOneNeverLeaves) {
  for (double kappa : {0.0, 0.5, 1.0}) {
    const impact_map<double> map(parameters<double>(kappa, 0.8));
    for (double tau : {0.0, 0.25, 0.75, 12.5}) {
      const step_result<double> s = map.forward({tau, 0.0});
      EXPECT_EQ(s.what, event::rest);
      EXPECT_EQ(s.state, (impact_state<double>{tau, 0.0}));
    }
  }
}

TEST(ImpactMap, BackwardFromRestHasNoUniquePast) {
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  for (double tau : {0.1, 0.4, map.phases().tau_d}) {
    const step_result<double> s = map.backward({tau, 0.0});
    EXPECT_EQ(s.what, event::rest);
    EXPECT_EQ(s.state, (impact_state<double>{tau, 0.0}));
  }
}

TEST(ImpactMap, BackwardFromALiftOffPhaseFindsTheGrazingFlight) {
  // (tau, 0) with tau in L is reached by a grazing flight: the backward map finds
  // its start, and the forward map from there comes back to (tau, 0).
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  for (double tau : {0.7, 0.75, 0.8, map.phases().tau_a}) {
    const step_result<double> b = map.backward({tau + 5, 0.0});
    EXPECT_EQ(b.what, event::flight);
    EXPECT_GT(b.state.w, 0.0);
    const step_result<double> f = map.forward(b.state);
    // Rounding b.state to double moves the touch by delta ~ 1e-16; the landing then
    // moves by sqrt(delta) where xi'' > 0, by delta^(1/3) at tau_A where xi'' = 0.
    const double spread = tau == map.phases().tau_a ? 1e-4 : 1e-7;
    EXPECT_NEAR(f.state.tau, tau + 5, spread) << tau;
    EXPECT_LT(f.state.w, spread) << tau;
  }
}

// Found by fuzz/fuzz_impact_map.cpp: from a phase with cos 2 pi tau < 0 a large kappa throws the
// ball up for about kappa / pi periods even from w = 1. A far-flight bound that takes the worst
// case cos = 1 never lets the walk jump: two evaluations per period (51 million at kappa = 1e8,
// 1.3 s; hours at 1e12, where an int count overflows). The landings are checked against mpfr50.
TEST(ImpactMap, AFarFlightOfALargeKappaJumpsOverItsPieces) {
  struct far_case {
    double kappa;
    impact_state<double> next;  // P(0.6, 1) from the double nearest 0.6 (chatter map --precision mpfr50)
    double spread;              // relative: the landing phase, s periods on, is rounded to eps s
  };
  for (const far_case& c : {far_case{1e4, {2576.7071080208441, 1711.7631600209580}, 1e-11},
                            far_case{1e8, {25751812.480140753, 28667659.822073486}, 1e-9}}) {
    const impact_map<double> map(parameters<double>(c.kappa, 0.5));
    const step_result<double> f = map.forward({0.6, 1.0});
    EXPECT_EQ(f.what, event::flight);
    EXPECT_NEAR(f.state.tau, c.next.tau, 4 * eps * c.next.tau) << c.kappa;
    EXPECT_NEAR(f.state.w, c.next.w, c.spread * c.next.w) << c.kappa;
    EXPECT_LT(f.evaluations, 20) << c.kappa;
    // The way back is far worse conditioned: a flight of s periods moves its landing by about
    // kappa s / w per unit of start phase, and the start phase is rounded to eps s. It must still
    // be one flight of few evaluations, and at kappa = 1e4 come back near (0.6, 1).
    const step_result<double> b = map.backward(f.state);
    EXPECT_EQ(b.what, event::flight);
    EXPECT_LT(b.evaluations, 20) << c.kappa;
    if (c.kappa == 1e4) {
      EXPECT_NEAR(b.state.tau, 0.6, 1e-5);
      EXPECT_NEAR(b.state.w, 1.0, 0.1);
    }
  }
  const impact_map<double> huge(parameters<double>(1e12, 0.5));
  EXPECT_LT(huge.forward({0.6, 1.0}).evaluations, 20);
  EXPECT_LT(huge.forward({0.25, 0.0}).evaluations, 20);  // from rest: the stick rule lifts off at tau_D
}

// Found by fuzz/fuzz_impact_map.cpp: below 1 / max (5.6e-309) a solver that forms 1 / s
// overflows, so g' = -inf, Newton's step is zero and the first bisection point passes for the
// root (kappa = 0: flight time 0.75 w, landing velocity 0.5 w); at the smallest subnormal a
// bracket that starts at 0 never comes down (w = 4.9e-324 lands after 4e-96).
TEST(ImpactMap, SubnormalVelocitiesFlyTheirFlightTime) {
  const impact_map<double> still(parameters<double>(0.0, 0.5));  // xi = w s - s^2: s = w exactly
  for (const double w : {5.4866389487661859e-310, 1e-320, 1e-300}) {
    const step_result<double> f = still.forward({0.0, w});
    EXPECT_NEAR(f.flight_time, w, 1e-9 * w) << w;
    EXPECT_NEAR(f.state.w, 0.5 * w, 1e-9 * w) << w;
  }
  const impact_map<double> map(parameters<double>(1.8, 0.5));
  const double c = 1 + 1.8 * std::sin(2 * std::acos(-1.0) * 0.3);  // flight time -> w / c as w -> 0
  const step_result<double> f = map.forward({0.3, 1e-315});        // 27 bits left in w
  EXPECT_NEAR(f.flight_time * c / 1e-315, 1.0, 1e-6);
  EXPECT_NEAR(f.state.w / (0.5 * 1e-315), 1.0, 1e-6);
  const double bottom = std::numeric_limits<double>::denorm_min();
  const step_result<double> g = map.forward({0.3, bottom});  // one bit: only the scale is right
  EXPECT_LE(g.flight_time, 4 * bottom);
  EXPECT_LE(g.state.w, 8 * bottom);
  EXPECT_LT(g.evaluations, 64);
}

// Found by fuzz/fuzz_impact_map.cpp (P^-1(P(x)) 2.8e-8 from x): an error law that takes Halley's
// constant at the first point only, where xi''' = 0 (cos 2 pi (tau + s) = 0), accepts a step of
// 0.09 after 1e4 periods whose error is 2.5e-8; the constants must drift over the step by the
// next derivative (xi'''' = -4 pi^2 (xi'' + 2)). The reference is the same step in quad.
TEST(ImpactMap, ALongFlightIsNotAcceptedOnAConstantThatVanishesAtThePoint) {
  const impact_map<double> map(parameters<double>(1.4, 0.95));
  const step_result<double> f = map.forward({-3.2, 10752.0});
  EXPECT_NEAR(f.state.tau, 10748.6622922236777, 64 * eps * f.flight_time);
  EXPECT_NEAR(f.state.w, 10214.4908501763542, 64 * eps * f.state.w);
  const step_result<double> b = map.backward(f.state);
  EXPECT_NEAR(b.state.tau, -3.2, 1e-10);
  EXPECT_NEAR(b.state.w, 10752.0, 1e-8);
}

TEST(ImpactMap, RejectsBrokenStates) {
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  EXPECT_THROW(map.forward({0.0, -1.0}), error);
  EXPECT_THROW(map.forward({std::nan(""), 1.0}), error);
  EXPECT_THROW(map.backward({0.0, std::numeric_limits<double>::infinity()}), error);
}

TEST(ImpactMap, CostsAFewEvaluationsPerImpact) {
  // The piece walk settles most pieces from their ends; Newton needs a handful.
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  long total = 0;
  int n = 0;
  for (const impact_state<double>& x : random_states(2000, 4)) {
    total += map.forward(x).evaluations;
    ++n;
  }
  EXPECT_LT(static_cast<double>(total) / n, 12.0);
}

TEST(ImpactMap, TinyVelocityAtAPhaseBoundaryFollowsTheCubicLaw) {
  // tau = 0.90625280945586506 lies within 4 eps of tau_A (kappa = 1.8), so double takes it as
  // tau_A, where c = 0: xi = w s - (2 pi kappa cos(2 pi tau_A) / 3) s^3 lands at s^2 = 3 w / (2 pi
  // kappa cos) with xi' = -2 w, and w' = 2 r w (closed form). Long double resolves the offset,
  // c(tau) = 2.25e-16, and the flight is the parabola's: s = w / c, w' = r w (chatter map with
  // --precision mpfr50 agrees to 19 digits). Where -s and -kappa sin(theta) s cancel in xi / s,
  // their rounding noise (eps s = 1e-173 here) must not stand in for w (found by fuzzing).
  const double tau = 0.90625280945586506;
  const double w = 3.9256727858340543e-314;
  const step_result<double> d = impact_map<double>(parameters<double>(1.8, 0.8)).forward({tau, w});
  EXPECT_EQ(d.what, event::flight);
  EXPECT_NEAR(d.state.w, 2 * 0.8 * w, 1e-6 * w);
  const double cos_a = std::cos(2 * std::numbers::pi * tau);
  EXPECT_NEAR(d.flight_time, std::sqrt(3 * w / (2 * std::numbers::pi * 1.8 * cos_a)), 1e-6 * d.flight_time);
  EXPECT_LT(d.evaluations, 10);
  const step_result<long double> l = impact_map<long double>(parameters<long double>(1.8L, 0.8L)).forward({tau, w});
  EXPECT_NEAR(static_cast<double>(l.state.w), 0.8 * w, 1e-6 * w);
}

}  // namespace
}  // namespace chatter

namespace chatter {
namespace {

TEST(ImpactMap, LongFlightsJumpOverPiecesWithoutSkippingTheLanding) {
  // v = 20 .. 2000: flights of 20 .. 2000 periods. The landing must lie between
  // the roots of the flight's lower and upper bounds, with no penetration before.
  const double kappa = 1.4;
  const impact_map<double> map(parameters<double>(kappa, 0.8));
  const double k_pi = kappa / M_PI, k_pi2 = kappa / (M_PI * M_PI);
  for (double w : {20.0, 200.0, 2000.0}) {
    for (double tau : {0.1, 0.6, 0.8}) {
      const step_result<double> s = map.forward({tau, w});
      const double p = w - k_pi;
      EXPECT_GT(s.flight_time, (p + std::sqrt(p * p - 4 * k_pi2)) / 2) << w;
      EXPECT_LT(s.flight_time, w + k_pi + std::sqrt(kappa) / M_PI) << w;
      const flight_constants<double> k(kappa);
      const flight<double> f(k, w, std::sin(2 * M_PI * tau), std::cos(2 * M_PI * tau));
      for (int j = 1; j < 20000; ++j) EXPECT_GT(f.at(s.flight_time * j / 20000).gap, -1e-9);
      const step_result<double> back = map.backward(s.state);
      EXPECT_NEAR(back.state.tau, tau, 1e-12 * w);
      EXPECT_NEAR(back.state.w, w, 1e-12 * w);
    }
  }
}

TEST(ImpactMap, BackwardOrbitsEscapeInsteadOfHanging) {
  // Each backward impact multiplies w by about 1/r: flights soon span more periods
  // than double resolves. The map says so (escape) and the orbit ends there.
  const impact_map<double> map(parameters<double>(1.1, 0.8));
  const orbit_end<double> end = iterate<double>(backward_map<double>{map}, {0.0, 1.0}, 100000);
  EXPECT_EQ(end.last, event::escape);
  EXPECT_LT(end.steps, 1000);
  EXPECT_GT(end.state.w, 1e9);
  const step_result<double> s = map.backward({0.0, 1e20});
  EXPECT_EQ(s.what, event::escape);
  EXPECT_EQ(s.state, (impact_state<double>{0.0, 1e20}));
}

TEST(ImpactMap, FlightsBeyondTheShortestPieceEscape) {
  // Just above kappa = 1 the lift-off phases last (1/pi) sqrt(2 (1 - 1/kappa)) = 6.7e-9 periods:
  // a flight of 1e9 periods cannot place its piece ends apart in double, so the step is an escape
  // (found by fuzzing, as an internal error). Shorter flights still fly, and the escape
  // span of an ordinary kappa is untouched.
  const double kappa = 1 + 0x1p-52;
  const impact_map<double> map(parameters<double>(kappa, 0.5));
  for (const direction d : {direction::forward, direction::backward}) {
    const step_result<double> far = map.step({0.3, 1e9}, d);
    EXPECT_EQ(far.what, event::escape);
    EXPECT_EQ(far.state, (impact_state<double>{0.3, 1e9}));
    EXPECT_EQ(map.step({0.3, 1e4}, d).what, event::flight);
  }
  const impact_map<double> ordinary(parameters<double>(1.8, 0.8));
  EXPECT_EQ(ordinary.forward({0.3, 1e12}).what, event::flight);
}

}  // namespace
}  // namespace chatter
