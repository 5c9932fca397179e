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
// Parameterisation: sigma in [-seed_levels, levels]. For sigma < 0 the point of the local
// manifold at distance d0 (1 - Theta)^(-sigma) (the part inside d0, down towards the
// detachment point); for sigma = k + u, 0 <= u < 1, the point P^-k of the local manifold's
// point at distance d0 (1 - Theta)^(-u). The tracker splits the curve where P^-k is
// discontinuous (an intermediate backward flight grazes: the set F^1).
//
// The local manifold. P_inf is invariant only as d -> 0: at d = 1e-3 a point of it is off
// the manifold by about 3 % of its w (lambda' - lambda_inf = O(d)). So the seed carries the
// next term, lambda(d) = lambda_inf (1 + mu d), with mu fixed once by invariance (the image
// of the point at d0 must lie on the same curve); the seed is then off by O(d0^2).
#include <cmath>
#include <cstdint>
#include <optional>

#include "chatter/analysis/curve_tracker.hpp"
#include "chatter/analysis/lambda_map.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/iterate.hpp"

namespace chatter {

template <real_number Real>
struct manifold_settings {
  int levels = 40;           // backward iterates of the fundamental domain
  int seed_levels = 40;      // forward iterates of it (the part near (tau_D, 0))
  Real seed_distance = Real(1) / 1000;  // d0: where the fundamental domain starts
  curve_view view;
  tracking_settings tracking;
};

// The manifold's point at parameter sigma (see above); empty where P^-k rests or escapes.
template <real_number Real>
class manifold_parameterisation {
 public:
  manifold_parameterisation(const impact_map<Real>& map, const Real& seed_distance)
      : map_(map), lambda_(lambda_fixed_point(map.params().r())),
        contraction_(Real(1) - lambda_theta(lambda_)), seed_distance_(seed_distance) {
    if (!(seed_distance > Real(0) && seed_distance < map.phases().sticking_length)) {
      throw error("invariant manifold: the seed distance must lie in (0, length of the sticking phase)");
    }
    mu_ = local_slope();
  }

  const Real& lambda_inf() const { return lambda_; }
  // mu of the local manifold lambda(d) = lambda_inf (1 + mu d).
  const Real& local_slope_mu() const { return mu_; }

  // The point of the local manifold at distance d before tau_D.
  impact_state<Real> local_point(const Real& d) const { return parabola_point(map_, Real(lambda_ * (1 + mu_ * d)), d); }
  // 1 - Theta(lambda_inf): what one impact does to the distance from tau_D.
  const Real& contraction() const { return contraction_; }

  // The level k = floor(sigma) (0 for sigma < 0): how many backward steps the point is from P_inf.
  static int level(const Real& sigma) {
    using std::floor;
    return sigma < Real(0) ? 0 : static_cast<int>(static_cast<double>(floor(sigma)));
  }

  std::optional<impact_state<Real>> operator()(const Real& sigma) const {
    using std::pow;
    const int k = level(sigma);
    const Real u = sigma - Real(k);
    const impact_state<Real> seed = local_point(Real(seed_distance_ * pow(contraction_, -u)));
    if (k == 0) return seed;
    const orbit_end<Real> end = iterate_periodic(backward_map<Real>{map_}, seed, k, [](std::int64_t, const step_result<Real>&) {});
    if (end.steps != k) return std::nullopt;
    return end.state;
  }

 private:
  // Invariance of the local curve at d0: the image of its point at d0 has lambda' with
  // lambda' / lambda_inf - 1 = mu d', which is linear enough in mu for two secant steps.
  Real local_slope() const {
    using std::abs;
    const Real d = seed_distance_;
    auto residual = [&](const Real& mu) {
      const step_result<Real> s = map_.forward(parabola_point(map_, Real(lambda_ * (1 + mu * d)), d));
      const Real d_next = map_.phases().tau_d - reduce_phase(s.state.tau);
      return parabola_lambda(map_, s.state) / lambda_ - 1 - mu * d_next;
    };
    Real a(0), b(1), fa = residual(a), fb = residual(b);
    for (int i = 0; i < 3 && fb != fa; ++i) {
      const Real c = b - fb * (b - a) / (fb - fa);
      a = b;
      fa = fb;
      b = c;
      fb = residual(b);
    }
    return b;
  }

  impact_map<Real> map_;
  Real lambda_;
  Real contraction_;
  Real seed_distance_;
  Real mu_{};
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
