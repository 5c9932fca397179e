#pragma once
// The invariant chattering region (ICR) as a shape (paper, section 5, Fig. 10): for
// kappa >= kappa_hat the invariant manifold from (tau_D, 0), followed backwards, comes down
// to the zero-velocity line at (tau_C, 0) in the lift-off phase of the period before; the
// ICR is the region between that arc and the zero-velocity line. Membership here is
// geometric (ray casting against the tracked arc); chattering_region.hpp decides it
// dynamically, and the tests hold the two against each other.
#include <cmath>
#include <optional>
#include <vector>

#include "chatter/analysis/chattering_region.hpp"
#include "chatter/analysis/invariant_manifold.hpp"
#include "chatter/error.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/roots/bisection.hpp"

namespace chatter {

template <real_number Real>
struct chattering_region_border {
  // The arc from (tau_D, 0) back to (tau_C, ~0), absolute phases (tau_C < tau_D < tau_C + 1).
  std::vector<impact_state<Real>> arc;
  Real tau_c;  // where the arc meets the zero-velocity line, bisected dynamically (refine_tau_c)
  Real tau_d;

  // Whether x (any period) lies in the region; the zero-velocity segment [tau_C, tau_D] counts.
  bool contains(const impact_state<Real>& x) const {
    const double tau_c_d = static_cast<double>(tau_c);
    const double t0 = static_cast<double>(x.tau);
    const double t = t0 - std::floor(t0 - tau_c_d);  // in [tau_C, tau_C + 1)
    const double w = static_cast<double>(x.w);
    if (t > static_cast<double>(tau_d)) return false;
    if (w == 0) return true;
    // Ray casting upwards from (t, w): count crossings of the arc above the point. The
    // closing segment lies on w = 0, below every state with w > 0.
    bool inside = false;
    for (std::size_t i = 1; i < arc.size(); ++i) {
      const double x0 = static_cast<double>(arc[i - 1].tau), x1 = static_cast<double>(arc[i].tau);
      if ((x0 <= t) == (x1 <= t)) continue;
      const double y0 = static_cast<double>(arc[i - 1].w), y1 = static_cast<double>(arc[i].w);
      const double y = y0 + (y1 - y0) * (t - x0) / (x1 - x0);
      if (y > w) inside = !inside;
    }
    return inside;
  }

  // Area in the (tau, w) plane (shoelace over the arc and the closing segment).
  double area() const {
    double twice = 0;
    for (std::size_t i = 1; i < arc.size(); ++i) {
      twice += static_cast<double>(arc[i - 1].tau) * static_cast<double>(arc[i].w) -
               static_cast<double>(arc[i].tau) * static_cast<double>(arc[i - 1].w);
    }
    return std::abs(twice) / 2;
  }
};

// tau_C to the resolution of the type. The tracked arc meets w = 0 like a square root, so its
// last point is only a few digits from (tau_C, 0). But tau_C is also where the zero-velocity
// line enters the region: from (tau, 0) just after it the ball lifts off, lands and comes to
// rest before tau_D; just before it, not. Bisection on that (dynamic) test, in a bracket of
// 1e-3 around the tracked value; if the bracket does not hold, the tracked value stays.
template <real_number Real>
Real refine_tau_c(const impact_map<Real>& map, const Real& tracked) {
  const zeno_map<Real> exact{map, zeno_policy::resolve};
  auto inside = [&](const Real& tau) {
    return chatters_before_detachment(exact, impact_state<Real>{tau, Real(0)}, 100000).in_region();
  };
  const Real lowest = map.phases().tau_d - Real(1) + tolerance<Real>::phase_snap(tracked);
  Real lo = tracked - Real(1) / 1000, hi = tracked + Real(1) / 1000;
  if (lo < lowest) lo = lowest;
  if (inside(lo) || !inside(hi)) return tracked;
  // A tolerance finer than the type: the bisection ends where no phase lies strictly inside.
  const bisection_result<Real> b =
      bisect([&](const Real& tau) { return inside(tau) ? bracket_side::hi : bracket_side::lo; }, lo, hi,
             tolerance<Real>(precision_bits<Real>() + 4));
  if (!b.converged()) throw error("internal: the bisection of tau_C did not reach the type's resolution");
  return b.hi;
}

// Backward levels enough for the manifold to grow from d0 to the size of a period, four times
// over: the curve grows by 1 / (1 - Theta_inf) per level, 1.14 at r = 0.8 (208 levels) but
// only 1.03 at r = 0.95 (900).
template <real_number Real>
int chattering_region_levels(const impact_map<Real>& map, const Real& seed_distance) {
  using std::log;
  const Real g = Real(1) - lambda_theta(lambda_fixed_point(map.params().r()));
  return static_cast<int>(std::ceil(4 * static_cast<double>(log(seed_distance) / log(g))));
}

// The ICR's border from the manifold's first branch, tracked until it breaks. Empty if that
// branch does not end on the zero-velocity line within max_levels backward iterates (0: as
// chattering_region_levels; for kappa < kappa_hat the manifold is an open curve that never
// comes back down).
template <real_number Real>
std::optional<chattering_region_border<Real>> find_chattering_region(const impact_map<Real>& map, int max_levels = 0,
                                                                     const tracking_settings& tracking = {}) {
  manifold_settings<Real> s;
  s.levels = max_levels > 0 ? max_levels : chattering_region_levels(map, s.seed_distance);
  s.view.w_max = 4;  // the arc stays far below (w < 0.3 at kappa = 1.4); beyond, the branch counts as gone
  s.tracking = tracking;
  s.tracking.first_branch_only = true;
  const tracked_curve<Real> c = invariant_manifold(map, s);
  if (c.branches.empty()) return std::nullopt;
  const auto& branch = c.branches.front();
  const impact_state<Real> end = branch.back().x;
  const Real phase = reduce_phase(end.tau);
  // Where the arc meets the zero line the tracker has refined to the resolution of sigma, so
  // w there is a few digits from zero (it falls like a square root of the distance in sigma).
  const bool on_zero_line = end.w < Real(1e-4) && phase > map.phases().tau_d && phase < map.phases().tau_a;
  if (!on_zero_line || !(end.tau < map.phases().tau_d && end.tau > map.phases().tau_d - Real(1))) return std::nullopt;
  chattering_region_border<Real> out{{}, refine_tau_c(map, end.tau), map.phases().tau_d};
  out.arc.reserve(branch.size() + 2);
  out.arc.push_back({map.phases().tau_d, Real(0)});
  for (const curve_point<Real>& p : branch) out.arc.push_back(p.x);
  out.arc.push_back({out.tau_c, Real(0)});
  return out;
}

}  // namespace chatter
