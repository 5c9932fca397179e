#pragma once
// The invariant manifold from the detachment point (tau_D, 0) (paper, section 5): the
// states whose forward orbit runs into (tau_D, 0) along the invariant parabola P_inf,
// i.e. whose accumulation point is exactly a detachment instant. Near (tau_D, 0) it is
// P_inf itself; P moves its points towards tau_D by the factor 1 - Theta(lambda_inf)
// per impact, so the segment of P_inf between the distances d0 and d0 / (1 - Theta)
// before tau_D is a fundamental domain, and the manifold is the union of its backward
// images P^-k. P^-1 attracts towards the manifold (f'(lambda_inf) > 1: under P the
// parabolas move away from lambda_inf), which makes growing it backwards stable.
//
// Parameterisation: sigma in [-seed_levels, levels]; sigma = k + u, 0 <= u < 1, is the point k
// impacts (backwards) beyond the fundamental domain's point at distance d0 (1 - Theta)^(-u);
// negative k lie inside d0, towards the detachment point. The tracker splits the curve where
// P^-k is discontinuous (an intermediate backward flight grazes: the set F^1).
//
// The local manifold and the digits of the points. P_inf is invariant only as d -> 0: at
// d = 1e-3 a point of it is off the manifold by about 3 % of its w (lambda' - lambda_inf = O(d)).
// The local manifold carries the next two terms, lambda(d) = lambda_inf (1 + mu d + nu d^2),
// fixed once by invariance (the image of a point must lie on the same curve), so it is off by
// O(d^3): 3e-9 of w at d0 = 1e-3. Every backward step shrinks that offset by f'(lambda_inf)
// (1.25 at r = 0.8): 3e-10 at level 10, 5e-12 at level 31 (tested against a seed 40 levels
// deeper). Seeding deeper (inner_levels > 0) would shrink it further but stretches the parameter
// along the curve by 1 / (1 - Theta) per level, and next to discontinuities the rounding of a
// stretched parameter splits the curve into fragments; so the default is 0.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "chatter/analysis/curve_tracker.hpp"
#include "chatter/analysis/lambda_map.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/iterate.hpp"

namespace chatter {

template <real_number Real>
struct manifold_settings {
  int levels = 40;                      // backward iterates of the fundamental domain
  int seed_levels = 40;                 // forward iterates of it (the part near (tau_D, 0)): sigma >= -seed_levels
  Real seed_distance = Real(1) / 1000;  // d0: where the fundamental domain starts
  curve_view view;
  tracking_settings tracking;
};

// d0 >= 2^min_seed_distance_exponent: the local manifold's points have w ~ d0^2, and the fit
// divides by d0, so d0^2 must be a normal number of the type, with 2^10 to spare.
template <real_number Real>
constexpr int min_seed_distance_exponent() {
  return (std::numeric_limits<Real>::min_exponent - 1) / 2 + 10;
}

// The manifold's point at parameter sigma (see above); empty where P^-k rests or escapes.
template <real_number Real>
class manifold_parameterisation {
 public:
  manifold_parameterisation(const impact_map<Real>& map, const Real& seed_distance, int inner_levels = 0)
      : map_(map),
        lambda_(lambda_fixed_point(map.params().r())),
        contraction_(Real(1) - lambda_theta(lambda_)),
        seed_distance_(seed_distance),
        inner_levels_(inner_levels) {
    using std::ldexp;
    if (!(seed_distance >= ldexp(Real(1), min_seed_distance_exponent<Real>()) &&
          seed_distance < map.phases().sticking_length)) {
      throw error(
          "invariant manifold: the seed distance must lie in [2^min_seed_distance_exponent, length of the sticking "
          "phase)");
    }
    if (inner_levels < 0) throw error("invariant manifold: inner levels must be >= 0");
    fit_local_manifold();
  }

  int inner_levels() const { return inner_levels_; }

  const Real& lambda_inf() const { return lambda_; }
  // mu of the local manifold lambda(d) = lambda_inf (1 + mu d).
  const Real& local_slope_mu() const { return mu_; }
  const Real& local_curvature_nu() const { return nu_; }

  // The point of the local manifold at distance d before tau_D.
  impact_state<Real> local_point(const Real& d) const {
    return parabola_point(map_, Real(lambda_ * (1 + d * (mu_ + nu_ * d))), d);
  }
  // 1 - Theta(lambda_inf): what one impact does to the distance from tau_D.
  const Real& contraction() const { return contraction_; }

  // The level k = floor(sigma) (0 for sigma < 0): how many backward steps the point is from P_inf.
  static int level(const Real& sigma) {
    using std::floor;
    return sigma < Real(0) ? 0 : static_cast<int>(static_cast<double>(floor(sigma)));
  }

  std::optional<impact_state<Real>> operator()(const Real& sigma) const {
    using std::floor;
    using std::pow;
    const int k = static_cast<int>(static_cast<double>(floor(sigma)));
    // Deep inside, the local manifold itself is exact to the rounding: O(d^3) at d < 3.4e-4.
    if (k < -inner_levels_) return local_point(Real(seed_distance_ * pow(contraction_, -sigma)));
    const Real u = sigma - Real(k);
    const int steps = inner_levels_ + k;
    const impact_state<Real> seed = local_point(Real(seed_distance_ * pow(contraction_, Real(inner_levels_) - u)));
    if (steps == 0) return seed;
    const orbit_end<Real> end =
        iterate_periodic(backward_map<Real>{map_}, seed, steps, [](std::int64_t, const step_result<Real>&) {});
    if (end.steps != steps) return std::nullopt;
    return end.state;
  }

 private:
  // Invariance of the local curve lambda(d) = lambda_inf (1 + mu d + nu d^2): the image of its
  // point at d has lambda' / lambda_inf - 1 = mu d' + nu d'^2. Imposed at d0 and d0 / 2; the
  // residuals are affine in (mu, nu) to high order, so two Newton steps with a difference
  // Jacobian settle both.
  void fit_local_manifold() {
    const Real d[2] = {seed_distance_, seed_distance_ / 2};
    auto residual = [&](const Real& mu, const Real& nu, int i) {
      const Real lambda = lambda_ * (1 + d[i] * (mu + nu * d[i]));
      const step_result<Real> s = map_.forward(parabola_point(map_, lambda, d[i]));
      const Real e = map_.phases().tau_d - reduce_phase(s.state.tau);
      return parabola_lambda(map_, s.state) / lambda_ - 1 - e * (mu + nu * e);
    };
    Real mu(0), nu(0);
    const Real h_mu(1), h_nu = Real(1) / seed_distance_;
    for (int iteration = 0; iteration < 2; ++iteration) {
      Real r[2], a[2], b[2];
      for (int i = 0; i < 2; ++i) {
        r[i] = residual(mu, nu, i);
        a[i] = (residual(mu + h_mu, nu, i) - r[i]) / h_mu;
        b[i] = (residual(mu, nu + h_nu, i) - r[i]) / h_nu;
      }
      const Real det = a[0] * b[1] - a[1] * b[0];
      if (det == Real(0)) break;
      mu -= (r[0] * b[1] - r[1] * b[0]) / det;
      nu -= (a[0] * r[1] - a[1] * r[0]) / det;
    }
    mu_ = mu;
    nu_ = nu;
  }

  impact_map<Real> map_;
  Real lambda_;
  Real contraction_;
  Real seed_distance_;
  int inner_levels_;
  Real mu_{};
  Real nu_{};
};

template <real_number Real>
tracked_curve<Real> invariant_manifold(const impact_map<Real>& map, const manifold_settings<Real>& s) {
  if (s.levels < 1 || s.seed_levels < 0) throw error("invariant manifold: levels >= 1 and seed levels >= 0");
  const manifold_parameterisation<Real> at(map, s.seed_distance);
  tracking_settings t = s.tracking;
  t.initial_points = std::max(t.initial_points, 4 * (s.levels + s.seed_levels));
  return track_curve<Real>(at, Real(-s.seed_levels), Real(s.levels), s.view, t);
}

}  // namespace chatter
