#include "chatter/analysis/invariant_manifold.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "chatter/iterate.hpp"

namespace chatter {
namespace {

// Distance in view units from x to the nearest segment of c (phases absolute).
double distance_to(const tracked_curve<double>& c, const impact_state<double>& x, const curve_view& v) {
  double best = INFINITY;
  for (const auto& b : c.branches) {
    for (std::size_t i = 1; i < b.size(); ++i) {
      const double ax = b[i - 1].x.tau / v.tau_span, ay = b[i - 1].x.w / v.w_span;
      const double bx = b[i].x.tau / v.tau_span - ax, by = b[i].x.w / v.w_span - ay;
      const double px = x.tau / v.tau_span - ax, py = x.w / v.w_span - ay;
      const double len = bx * bx + by * by;
      const double t = len > 0 ? std::clamp((px * bx + py * by) / len, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(px - t * bx, py - t * by));
    }
  }
  return best;
}

manifold_settings<double> figure_settings(int levels) {
  manifold_settings<double> s;
  s.levels = levels;
  s.view.w_max = 1.5;
  s.view.w_span = 1.5;
  return s;
}

TEST(InvariantManifold, Fig8BelowKappaHatItIsOneOpenCurve) {
  // kappa = 1.1 < kappa_hat, r = 0.8: no discontinuity; the curve leaves the view (w > 1.5)
  // and comes back, and those are its only breaks.
  const impact_map<double> map(parameters<double>(1.1, 0.8));
  const manifold_settings<double> s = figure_settings(56);
  const tracked_curve<double> c = invariant_manifold(map, s);
  EXPECT_EQ(c.jumps, 0);
  EXPECT_FALSE(c.truncated);
  ASSERT_GT(c.branches.size(), 1U);
  for (std::size_t i = 1; i < c.branches.size(); ++i) {
    const bool left_out = c.branches[i - 1].back().x.w > s.view.w_max;
    const bool right_out = c.branches[i].front().x.w > s.view.w_max;
    EXPECT_TRUE(left_out || right_out) << "break " << i << " inside the view";
  }
  // It starts at the detachment point along the invariant parabola.
  const auto& first = c.branches[0].front().x;
  const manifold_parameterisation<double> at(map, s.seed_distance);
  const double d = s.seed_distance * std::pow(at.contraction(), s.seed_levels);  // 4.7e-6
  EXPECT_NEAR(map.phases().tau_d - first.tau, d, 1e-15);
  EXPECT_NEAR(first.w, parabola_coefficient(map) * at.lambda_inf() * (1 + at.local_slope_mu() * d) * d * d, 1e-20);
}

TEST(InvariantManifold, Fig9AboveKappaHatItIsPiecewiseClosed) {
  // kappa = 1.4 > kappa_hat: the curve from (tau_D, 0) comes down to the zero-velocity
  // line at tau_C in the lift-off phase of the period before (the invariant chattering
  // region's border), and the later pieces are split where P^-1 is discontinuous.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const tracked_curve<double> c = invariant_manifold(map, figure_settings(52));
  EXPECT_GT(c.jumps, 0);
  const auto& border = c.branches[0];
  const impact_state<double> end = border.back().x;
  EXPECT_LT(end.w, 1e-5);
  const double phase_c = end.tau - std::floor(end.tau);
  EXPECT_GT(phase_c, map.phases().tau_d);
  EXPECT_LT(phase_c, map.phases().tau_a);
  EXPECT_NEAR(end.tau, -0.2503, 2e-3);  // measured here; the one period before tau_D = 0.6266
  // A closed piece: a later branch that starts and ends at the same state.
  bool closed = false;
  for (std::size_t i = 1; i < c.branches.size(); ++i) {
    const auto& b = c.branches[i];
    if (b.size() > 100 && std::hypot(b.front().x.tau - b.back().x.tau, b.front().x.w - b.back().x.w) < 1e-3)
      closed = true;
  }
  EXPECT_TRUE(closed);
}

TEST(InvariantManifold, ItsPointsMapOntoIt) {
  // P(x) of a tracked point at level >= 1 is a point of the manifold: within a few
  // steps of the polyline (the tracking resolution; measured <= 1e-4 view units).
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const manifold_settings<double> s = figure_settings(52);
  const tracked_curve<double> c = invariant_manifold(map, s);
  int checked = 0;
  for (const auto& b : c.branches) {
    for (std::size_t i = 0; i < b.size(); i += 97) {
      if (b[i].s < 1 || b[i].x.w > s.view.w_max) continue;
      const step_result<double> p = map.forward(b[i].x);
      if (p.state.w > s.view.w_max) continue;
      EXPECT_LT(distance_to(c, p.state, s.view), 2 * s.tracking.max_step) << "sigma " << b[i].s;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(InvariantManifold, NoSegmentBridgesAJump) {
  // The image of each segment's middle parameter lies next to the segment: a tracker
  // that joined the two sides of a discontinuity would fail here.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const manifold_settings<double> s = figure_settings(50);
  const tracked_curve<double> c = invariant_manifold(map, s);
  const manifold_parameterisation<double> at(map, s.seed_distance);
  for (const auto& b : c.branches) {
    for (std::size_t i = 1; i < b.size(); ++i) {
      if (b[i - 1].x.w > s.view.w_max || b[i].x.w > s.view.w_max) continue;
      const auto m = at((b[i - 1].s + b[i].s) / 2);
      ASSERT_TRUE(m.has_value());
      const double dx = (m->tau - (b[i - 1].x.tau + b[i].x.tau) / 2), dy = (m->w - (b[i - 1].x.w + b[i].x.w) / 2) / 1.5;
      ASSERT_LT(std::hypot(dx, dy), s.tracking.max_step) << "sigma " << b[i].s;
    }
  }
}

TEST(InvariantManifold, ItsSplitsAreGrazingBackwardFlights) {
  // The tracker splits where P^-k is discontinuous, and P^-1 is discontinuous only at F^1:
  // there one of two neighbouring backward flights ends tangentially. So at every split, the
  // backward orbits from the two sides agree up to a step at which one of them lands with
  // (almost) zero velocity (w ~ sqrt of the parameter resolution) and the other does not.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const manifold_settings<double> s = figure_settings(52);
  const tracked_curve<double> c = invariant_manifold(map, s);
  const manifold_parameterisation<double> at(map, s.seed_distance);
  int checked = 0, steep = 0;
  for (std::size_t i = 1; i < c.branches.size(); ++i) {
    const curve_point<double>& left = c.branches[i - 1].back();
    const curve_point<double>& right = c.branches[i].front();
    if (!(right.s - left.s < 1e-12) || left.x.w > s.view.w_max || right.x.w > s.view.w_max) continue;  // not a jump
    const int k = manifold_parameterisation<double>::level(left.s);
    ASSERT_EQ(k, manifold_parameterisation<double>::level(right.s));
    impact_state<double> a = *at(left.s - k);  // the seeds of the two sides (level 0)
    impact_state<double> b = *at(right.s - k);
    double smallest = INFINITY;
    for (int n = 0; n < k; ++n) {
      const step_result<double> pa = map.backward(a), pb = map.backward(b);
      if (std::abs(pa.state.tau - pb.state.tau) + std::abs(pa.state.w - pb.state.w) > 1e-4) {
        smallest = std::min(pa.state.w, pb.state.w);
        break;
      }
      a = pa.state;
      b = pb.state;
    }
    if (smallest == INFINITY) {
      // The two sides never part by 1e-4: a square-root steepness that the backward steps
      // after it stretched beyond a step at the resolution of sigma (fragments next to tau_C;
      // measured 5).
      ++steep;
      continue;
    }
    EXPECT_LT(smallest, 1e-3) << "split at sigma " << left.s;
    ++checked;
  }
  EXPECT_GT(checked, 5);
  EXPECT_LE(steep, 8);
}

TEST(InvariantManifold, TheSeedDistanceDoesNotMatter) {
  // The invariant parabola is exact only as d -> 0; P^-1 attracts towards the manifold,
  // so seeds at d0 = 1e-3 and 2.5e-4 give the same curve (to the tracking resolution).
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  manifold_settings<double> s = figure_settings(50);
  const tracked_curve<double> a = invariant_manifold(map, s);
  s.seed_distance = 2.5e-4;
  s.levels = 62;  // (1 - Theta_inf)^-12 = 4.97: the same stretch of curve
  const tracked_curve<double> b = invariant_manifold(map, s);
  const auto& border = a.branches[0];
  for (std::size_t i = 0; i < border.size(); i += 25) {
    EXPECT_LT(distance_to(b, border[i].x, s.view), 2 * s.tracking.max_step) << i;
  }
}

TEST(InvariantManifold, TheSeedDistanceKeepsWNormal) {
  // w ~ d0^2: the smallest d0 is 2^-501 in double (d0^2 = 2^-1002, 2^20 above the smallest normal).
  EXPECT_EQ(min_seed_distance_exponent<double>(), -501);
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const manifold_parameterisation<double> at_the_limit(map, std::ldexp(1.0, -501));
  EXPECT_GT(at_the_limit(-0.5)->w, 0.0);
  EXPECT_THROW(manifold_parameterisation<double>(map, std::ldexp(1.0, -502)), error);
  EXPECT_THROW(manifold_parameterisation<double>(map, 1e-320), error);
}

TEST(InvariantManifold, TheLocalManifoldIsThirdOrder) {
  // Reference: the manifold grown from 40 levels further in, d = 1e-3 (1 - Theta)^40 = 4.7e-6,
  // contracted towards the manifold by 40 backward steps. The local manifold
  // lambda_inf (1 + mu d + nu d^2) at d0 = 1e-3 must match it to O(d0^3) relative
  // (the bare parabola is off by 3e-2, mu alone by about 1e-5).
  for (double kappa : {1.2, 1.4, 2.0}) {
    const impact_map<double> map(parameters<double>(kappa, 0.8));
    const manifold_parameterisation<double> local(map, 1e-3, 0), deep(map, 1e-3, 40);
    for (double u : {0.0, 0.5, 0.9}) {
      const impact_state<double> b = *deep(u);
      const double d = map.phases().tau_d - b.tau;
      const double lambda = parabola_lambda(map, b) / local.lambda_inf();
      // measured up to 1.06e-8 (kappa = 2.0): O(d0^3) with a constant of about 10
      EXPECT_NEAR(lambda, 1 + d * (local.local_slope_mu() + local.local_curvature_nu() * d), 2e-8)
          << kappa << " d " << d;
      EXPECT_GT(std::abs(lambda - 1 - d * local.local_slope_mu()), 1e-8) << "mu alone would do";
    }
  }
}

TEST(InvariantManifold, ItsPointsLieOnIt) {
  // The default seed (the local manifold at d0) against one 40 levels deeper: a point of one lies
  // on the other (interpolated between its neighbours along the curve) to 1e-8 relative at
  // the fundamental domain, and closer with every level out.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const manifold_parameterisation<double> a(map, 1e-3), b(map, 1e-3, 40);
  for (double sigma : {0.5, 10.25, 20.5, 30.75}) {
    const impact_state<double> x = *a(sigma);
    // The neighbours on b's curve bracketing x.tau (tau decreases along sigma here).
    double lo = sigma - 0.01, hi = sigma + 0.01;
    ASSERT_GT(b(lo)->tau, x.tau);
    ASSERT_LT(b(hi)->tau, x.tau);
    for (int i = 0; i < 60; ++i) {
      const double mid = (lo + hi) / 2;
      (b(mid)->tau > x.tau ? lo : hi) = mid;
    }
    const impact_state<double> p = *b(lo), q = *b(hi);
    const double w = p.tau == q.tau ? p.w : p.w + (q.w - p.w) * (x.tau - p.tau) / (q.tau - p.tau);
    // Measured 3.3e-9, 3.1e-10, 3.8e-11, 4.6e-12: the seed's O(d0^3) offset, shrunk by
    // 1 / f'(lambda_inf) = 0.8 per backward step.
    EXPECT_NEAR(x.w / w, 1.0, 1e-8 * std::pow(0.8, sigma)) << sigma;
  }
}

TEST(InvariantManifold, ItsOrbitsRunIntoTheDetachmentPoint) {
  // The defining property, checked with P alone: from a point of the manifold's first
  // branch, forward impacts approach (tau_D, 0) along P_inf, lambda staying near lambda_inf.
  const impact_map<double> map(parameters<double>(1.4, 0.8));
  const manifold_settings<double> s = figure_settings(40);
  const tracked_curve<double> c = invariant_manifold(map, s);
  const auto& border = c.branches[0];
  const auto& start = *std::find_if(border.begin(), border.end(), [](const auto& p) { return p.s >= 20; });
  impact_state<double> x = start.x;
  const int k = static_cast<int>(std::floor(start.s)) + 10;
  const orbit_end<double> end =
      iterate_periodic(forward_map<double>{map}, x, k, [](std::int64_t, const step_result<double>&) {});
  ASSERT_EQ(end.steps, k);
  const double phase = end.state.tau - std::floor(end.state.tau);
  const double d = map.phases().tau_d - phase;
  EXPECT_GT(d, 0);
  EXPECT_LT(d, s.seed_distance);  // ten impacts past the seed: d0 (1 - Theta)^10 = 2.6e-4
  EXPECT_NEAR(parabola_lambda(map, end.state), lambda_fixed_point(0.8), 0.02);
}

}  // namespace
}  // namespace chatter
