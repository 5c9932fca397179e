#pragma once
// How one orbit meets accumulation points under an accumulation policy (section 2 of the paper:
// the pure map cannot pass them, the exact motion passes each one and lifts off again, a plain
// floating-point iteration passes them only once w rounds to zero). Counting them over a long
// orbit, with the first limit phase tau_inf, shows the three behaviours side by side.
#include <cstdint>
#include <optional>

#include "chatter/iterate.hpp"

namespace chatter {

template <real_number Real>
struct accumulation_tally {
  std::int64_t impacts = 0;           // steps computed (fewer than asked if the orbit ended)
  std::int64_t accumulations = 0;     // steps that ended in an accumulation point (accumulation or stuck)
  std::optional<Real> first_tau_inf;  // the absolute phase of the first one
  event last = event::flight;         // the last step's event, or what ended the orbit (rest, escape)
};

// The tally of `impacts` steps of `map` from `start` (absolute phases, iterate_periodic), under
// whichever policy the map carries: counting is meaningful under all three.
template <real_number Real, class Map>
requires discrete_map<Map, Real> accumulation_tally<Real> tally_accumulations(const Map& map,
                                                                              const impact_state<Real>& start,
                                                                              std::int64_t impacts) {
  accumulation_tally<Real> t;
  const orbit_end<Real> end =
      iterate_periodic<Real>(map, start, impacts, [&](std::int64_t, const step_result<Real>& r) {
        if (r.what != event::accumulation && r.what != event::stuck) return;
        ++t.accumulations;
        if (!t.first_tau_inf) t.first_tau_inf = r.state.tau;
      });
  t.impacts = end.steps;
  t.last = end.last;
  return t;
}

}  // namespace chatter
