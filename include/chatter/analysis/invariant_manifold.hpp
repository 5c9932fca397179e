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
// Parameterisation: sigma in [-seed_levels, levels]. For sigma < 0 the point of P_inf at
// distance d0 (1 - Theta)^(-sigma) (the part of the manifold inside d0, down towards
// the detachment point); for sigma = k + u, 0 <= u < 1, the point P^-k of the parabola
// point at distance d0 (1 - Theta)^(-u). The tracker splits the curve where P^-k is
// discontinuous (an intermediate backward flight grazes: the set F^1).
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
  }

  const Real& lambda_inf() const { return lambda_; }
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
    const impact_state<Real> seed = parabola_point(map_, lambda_, Real(seed_distance_ * pow(contraction_, -u)));
    if (k == 0) return seed;
    const orbit_end<Real> end = iterate_periodic(backward_map<Real>{map_}, seed, k, [](std::int64_t, const step_result<Real>&) {});
    if (end.steps != k) return std::nullopt;
    return end.state;
  }

 private:
  impact_map<Real> map_;
  Real lambda_;
  Real contraction_;
  Real seed_distance_;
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
