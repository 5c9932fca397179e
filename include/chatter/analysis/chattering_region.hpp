#pragma once
// The invariant chattering region (ICR) of the paper's section 5, by its dynamic
// definition: a state x lies in the ICR iff its forward orbit under the exact motion reaches
// an accumulation point tau_inf no later than the next detachment instant after x.tau, i.e.
// the ball chatters and comes to rest within the excitation period it is in ("directly
// experiences chattering in its immediate future"). The geometric description (the region
// under the invariant manifold between (tau_C, 0) and (tau_D, 0)) is a separate test; this
// one needs no manifold and holds for any state.
//
// "The next detachment instant after tau" is the smallest tau_D + k > tau. A phase at a
// detachment instant (within the map's phase snap) counts as at it, so from (tau_D, 0),
// the lift-off, the next one is tau_D + 1: that is the detachment point's own test, the
// threshold kappa_hat of threshold.hpp.
#include <cmath>
#include <cstdint>

#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/error.hpp"
#include "chatter/iterate.hpp"
#include "chatter/model/phase.hpp"
#include "chatter/roots/tolerance.hpp"

namespace chatter {

enum class region_verdict {
  inside,     // the orbit comes to rest by the next detachment instant
  outside,    // an impact after the next detachment instant, or an accumulation past it
  undecided,  // budget spent, escape, or the orbit came closer to the detachment instant
              // than this precision resolves (the border itself: kappa = kappa_hat for tau_D)
};

template <real_number Real>
struct chattering_region_test {
  region_verdict verdict;
  Real tau_inf;          // inside: where the ball comes to rest; otherwise the last phase reached
  Real detachment;       // the detachment instant the orbit had to come to rest by
  std::int64_t impacts;  // explicit impacts computed (the summed chattering tail not counted)
  event last;            // the event of the step that decided

  bool in_region() const { return verdict == region_verdict::inside; }
};

// How close (in periods) to the detachment instant an impact may come before the phase
// stops telling sides apart: a few ulps of the absolute phase (the impacts of a border
// orbit approach (tau_D + k, 0) along the invariant parabola, never reaching it).
template <real_number Real>
Real detachment_resolution(const Real& detachment) {
  return 64 * tolerance<Real>::phase_snap(detachment);
}

// The dynamic ICR membership test of x, with at most `budget` steps of `dynamics`: x is in the
// region iff its entry index (chattering_entry.hpp) is 0. On top of it: the border (an impact
// within detachment_resolution below the detachment instant is undecided, not followed for
// ever), and a summed tail that runs past the detachment instant counts as outside. The
// dynamics must reach accumulation points, as for the entry: resolve or stall, which agree.
template <class Dynamics, real_number Real = map_real_t<Dynamics>>
requires zeno_dynamics<Dynamics, Real> chattering_region_test<Real> chatters_before_detachment(
    const Dynamics& dynamics, const impact_state<Real>& x, std::int64_t budget) {
  require_accumulation_points(dynamics.policy(), "chattering region");
  if (!dynamics.phases().lifts_off) throw error("chattering region: needs kappa > 1 (a detachment phase)");
  if (budget < 1) throw error("chattering region: the impact budget must be >= 1");
  const Real detachment = next_detachment(dynamics.phases(), x.tau);
  const Real resolution = detachment_resolution(detachment);
  const chattering_entry_result<Real> e = chattering_entry(
      dynamics, x, 0,
      [&](std::int64_t n, const impact_state<Real>& y) { return n < budget && !(detachment - y.tau < resolution); });
  const bool rested = e.last == event::accumulation || e.last == event::stuck || e.last == event::stick;
  chattering_region_test<Real> t{region_verdict::undecided, rested ? e.tau_inf : e.last_state.tau, detachment,
                                 e.impacts, e.last};
  if (e.status == entry_status::entered) {
    t.verdict = region_verdict::inside;
  } else if (e.status == entry_status::not_within) {
    // Past the detachment instant; an impact within the phase snap below it stays undecided.
    if (e.last_state.tau > detachment) t.verdict = region_verdict::outside;
  } else if (rested && e.tau_inf > detachment) {
    t.verdict = region_verdict::outside;
  }
  return t;
}

}  // namespace chatter
