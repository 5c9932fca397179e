#pragma once
// The invariant chattering region (ICR) of the paper's section 5, by its dynamic
// definition: a state x lies in the ICR iff its forward orbit under the exact map
// (zeno_policy::resolve) reaches an accumulation point tau_inf no later than the next
// detachment instant after x.tau, i.e. the ball chatters and comes to rest within the
// excitation period it is in ("directly experiences chattering in its immediate future").
// The geometric description (the region under the invariant manifold between (tau_C, 0)
// and (tau_D, 0)) is a separate test; this one needs no manifold and holds for any state.
//
// "The next detachment instant after tau" is the smallest tau_D + k > tau. A phase at a
// detachment instant (within the map's phase snap) counts as at it, so from (tau_D, 0),
// the lift-off, the next one is tau_D + 1: that is the detachment point's own test, the
// threshold kappa_hat of threshold.hpp.
#include <cmath>
#include <cstdint>

#include "chatter/accumulation.hpp"
#include "chatter/error.hpp"
#include "chatter/impact_map.hpp"
#include "chatter/iterate.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/roots/tolerance.hpp"

namespace chatter {

// The smallest detachment instant tau_D + k > tau; within the phase snap of one counts as at it.
template <real_number Real>
Real next_detachment(const phase_geometry<Real>& g, const Real& tau) {
  using std::floor;
  return g.tau_d + floor(tau - g.tau_d + tolerance<Real>::phase_snap(tau)) + 1;
}

// Its k, as an integer (orbits that count periods compare these exactly).
template <real_number Real>
std::int64_t next_detachment_index(const phase_geometry<Real>& g, const Real& tau) {
  using std::floor;
  return static_cast<std::int64_t>(floor(tau - g.tau_d + tolerance<Real>::phase_snap(tau))) + 1;
}

// The smallest detachment instant tau_D + k >= tau (within the phase snap): where a ball
// that came to rest at tau lifts off again.
template <real_number Real>
Real detachment_at_or_after(const phase_geometry<Real>& g, const Real& tau) {
  using std::ceil;
  return g.tau_d + ceil(tau - g.tau_d - tolerance<Real>::phase_snap(tau));
}

enum class region_verdict {
  inside,     // the orbit comes to rest by the next detachment instant
  outside,    // an impact after the next detachment instant, or an accumulation past it
  undecided,  // budget spent, escape, or the orbit came closer to the detachment instant
              // than this precision resolves (the border itself: kappa = kappa_hat for tau_D)
};

template <real_number Real>
struct chattering_region_test {
  region_verdict verdict;
  Real tau_inf;         // inside: where the ball comes to rest; otherwise the last phase reached
  Real detachment;      // the detachment instant the orbit had to come to rest by
  std::int64_t impacts;  // explicit impacts computed (the summed chattering tail not counted)
  event last;           // the event of the step that decided

  bool in_region() const { return verdict == region_verdict::inside; }
};

// How close (in periods) to the detachment instant an impact may come before the phase
// stops telling sides apart: a few ulps of the absolute phase (the impacts of a border
// orbit approach (tau_D + k, 0) along the invariant parabola, never reaching it).
template <real_number Real>
Real detachment_resolution(const Real& detachment) {
  return 64 * tolerance<Real>::phase_snap(detachment);
}

// The dynamic ICR membership test of x, with at most `budget` steps of the map.
template <real_number Real>
chattering_region_test<Real> chatters_before_detachment(const impact_map<Real>& map, const impact_state<Real>& x,
                                                        std::int64_t budget) {
  if (!map.phases().lifts_off) throw error("chattering region: needs kappa > 1 (a detachment phase)");
  if (budget < 1) throw error("chattering region: the impact budget must be >= 1");
  const phase_geometry<Real>& g = map.phases();
  const Real detachment = next_detachment(g, x.tau);
  const Real resolution = detachment_resolution(detachment);
  chattering_region_test<Real> t{region_verdict::undecided, x.tau, detachment, 0, event::flight};
  impact_state<Real> previous = x;
  const zeno_map<Real> z{map, zeno_policy::resolve};
  const orbit_end<Real> end = iterate_periodic<Real>(z, x, budget, [&](std::int64_t n, const step_result<Real>& s) {
    t.last = s.what;
    if (s.what == event::accumulation || s.what == event::stick) {
      // A stick starts from rest at the previous state (x itself, or a grazing landing).
      t.tau_inf = s.what == event::stick ? previous.tau : s.state.tau;
      t.impacts = n - 1;
      t.verdict = t.tau_inf <= detachment ? region_verdict::inside : region_verdict::outside;
      return false;
    }
    t.impacts = n;
    t.tau_inf = s.state.tau;
    previous = s.state;
    if (s.state.tau > detachment) {
      t.verdict = region_verdict::outside;
      return false;
    }
    if (detachment - s.state.tau < resolution) return false;  // undecided: on the border
    return true;
  });
  if (end.last == event::escape) t.last = event::escape;
  return t;
}

}  // namespace chatter
