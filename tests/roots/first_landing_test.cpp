#include "chatter/roots/first_landing.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "chatter/impact_map.hpp"
#include "chatter/real_types.hpp"

namespace chatter {
namespace {

// The flight from phase tau with velocity v, for kappa > 1, with its convexity schedule.
struct test_flight {
  flight_constants<long double> k;
  phase_geometry<long double> g;
  long double tau, v;

  departure<long double> start() const {
    return depart(g, tau, classify(g, tau, tolerance<long double>::phase_snap(tau)), direction::forward);
  }
  flight<long double> f() const { return {k, v, start().sin_phase, start().cos_phase}; }
  convexity_schedule<long double> pieces() const { return start().pieces; }
};

// Reference by brute force: the first sign change of xi on a grid of n points,
// refined by bisection. It can only miss roots, never invent one.
long double sampled_first_root(const flight<long double>& f, long double s_end, int n) {
  long double prev = 0;
  for (int i = 1; i <= n; ++i) {
    const long double s = s_end * i / n;
    if (f.at(s).gap <= 0) {
      long double lo = prev, hi = s;
      for (int j = 0; j < 80; ++j) {
        const long double mid = (lo + hi) / 2;
        (mid > 0 && f.at(mid).gap > 0 ? lo : hi) = mid;
      }
      return hi;
    }
    prev = s;
  }
  return s_end;
}

TEST(FirstLanding, NeverLaterThanADenseGridAndNeverAfterAPenetration) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<long double> u(0, 1);
  for (long double kappa : {1.1L, 1.4L, 2.0L, 5.0L}) {
    const test_flight base{flight_constants<long double>(kappa), phase_geometry<long double>(kappa), 0, 0};
    for (int i = 0; i < 150; ++i) {
      test_flight t = base;
      t.tau = u(rng);
      t.v = 4 * u(rng);
      const flight<long double> f = t.f();
      const landing<long double> l = first_landing(f, t.pieces(), tolerance<long double>{});
      const long double grid = sampled_first_root(f, f.duration_bound(), 20000);
      // The grid can only find a later root (it skipped one) or the same one.
      EXPECT_LE(l.s, grid * (1 + 1e-12L)) << "kappa=" << kappa << " tau=" << t.tau << " v=" << t.v;
      for (int j = 1; j < 2000; ++j) {
        const long double s = l.s * j / 2000;
        EXPECT_GT(f.at(s).gap, -tolerance<long double>::gap_resolution(f.gap_scale(s)));
      }
      EXPECT_LE(l.velocity, 0);
    }
  }
}

// A flight that just touches the table at phase tau_g in L: the backward flight
// from (tau_g, 0), computed in 50 digits, gives its start.
struct grazing_case {
  double tau0;
  double w0;
  double tau_g;
};

grazing_case make_grazing(double kappa, double r, double tau_g) {
  const impact_map<mpfr50> m{parameters<mpfr50>(mpfr50(kappa), mpfr50(r))};
  const step_result<mpfr50> b = m.backward({mpfr50(tau_g), mpfr50(0)});
  return {static_cast<double>(b.state.tau), static_cast<double>(b.state.w), tau_g};
}

TEST(FirstLanding, AThinDipBelowTheTableIsNotSkipped) {
  // Lowering the grazing flight by dw dips it below the table by about dw * s over
  // a phase interval of width ~ sqrt(dw): at dw = 1e-12 a grid of 10^4 points over
  // the flight misses it. The landing must come at the dip, with w ~ sqrt(dw).
  const double kappa = 1.8, r = 0.8;
  const impact_map<double> map(parameters<double>(kappa, r));
  const phase_geometry<double> g(kappa);
  for (double tau_g : {g.tau_d + 0.02, 0.75, g.tau_a - 0.03}) {
    const grazing_case c = make_grazing(kappa, r, tau_g + 1.0);
    for (double dw : {1e-6, 1e-9, 1e-12}) {
      const step_result<double> below = map.forward({c.tau0, c.w0 - dw});
      EXPECT_NEAR(below.state.tau, c.tau_g, 10 * std::sqrt(dw)) << tau_g << " " << dw;
      EXPECT_GT(below.state.w, 0.0);
      EXPECT_LT(below.state.w, 50 * std::sqrt(dw));
      const step_result<double> above = map.forward({c.tau0, c.w0 + dw});
      EXPECT_GT(above.state.tau, c.tau_g + 0.01) << "flies past the touching point";
    }
  }
}

TEST(FirstLanding, ExactGrazingIsReportedAsGrazing) {
  const double kappa = 1.8, r = 0.8;
  const impact_map<double> map(parameters<double>(kappa, r));
  const grazing_case c = make_grazing(kappa, r, 1.75);
  const step_result<double> s = map.forward({c.tau0, c.w0});
  // Within double's resolution the flight touches: either a grazing event or an
  // impact at the touching point with a velocity of order sqrt(eps).
  EXPECT_NEAR(s.state.tau, 1.75, 1e-7);
  EXPECT_LT(s.state.w, 1e-6);
  if (s.what == event::grazing) {
    EXPECT_EQ(s.state.w, 0.0);
  }
}

TEST(FirstLanding, AFirstPieceTheFarBoundClearsIsNotLookedAt) {
  // kappa = 1.1, from tau = 0.5326 (in S, 0.149 before tau_D) with v = 1.088. The far bound gives
  // xi > 0 on (0.032, 1.399), so the walk jumps from the start to the last piece end below 1.399
  // (1.286, the end of the second lift-off piece) without looking at the first piece's end. The
  // next piece ends past the duration bound (1.77), so it is the last, and the flight lands in it
  // at 1.4296 after one full evaluation and a carried step: 2 evaluations, where looking at the
  // first piece end would make 3.
  const test_flight t{flight_constants<long double>(1.1L), phase_geometry<long double>(1.1L), 0.5326L, 1.088L};
  const flight<long double> f = t.f();
  const landing<long double> l = first_landing(f, t.pieces(), tolerance<long double>{});
  EXPECT_NEAR(static_cast<double>(l.s), static_cast<double>(sampled_first_root(f, f.duration_bound(), 20000)), 1e-9);
  EXPECT_GT(l.s, 1.42L);
  EXPECT_EQ(l.evaluations, 2);
}

TEST(FirstLanding, KappaBelowOneHasOneConcavePiece) {
  const flight_constants<double> k(0.7);
  const flight<double> f(k, 1.0, 0.0, 1.0);
  const landing<double> l = first_landing(f, {true, true, 0.0, 0.0, 0.0, 0.0, 0.0}, tolerance<double>{});
  EXPECT_NEAR(f.at(l.s).gap, 0.0, 1e-15);
  EXPECT_GT(l.s, 0.5);
  EXPECT_LT(l.evaluations, 12);
}

}  // namespace
}  // namespace chatter
