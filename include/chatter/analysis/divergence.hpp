#pragma once
// Where two computations of one orbit part. The paper explains its paradox by tiny numerical
// errors that switch trajectories between attractors; the same orbit computed in two precisions
// shows how many impacts of the lower one can be trusted: the first impact whose phase is off by
// more than a threshold. Chaotic transients lose digits at every impact, so that impact grows
// with the precision.
#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "chatter/iterate.hpp"
#include "chatter/model/state.hpp"
#include "chatter/real.hpp"
#include "chatter/real_types.hpp"

namespace chatter {

// The start and the states after impacts 1..N of `map` (absolute phases, iterate_periodic);
// fewer if the orbit ends early (rest, escape, stuck).
template <real_number Real, class Map>
requires discrete_map<Map, Real> std::vector<impact_state<Real>> orbit_states(const Map& map,
                                                                              const impact_state<Real>& start,
                                                                              std::int64_t impacts) {
  std::vector<impact_state<Real>> states{start};
  iterate_periodic<Real>(map, start, impacts,
                         [&](std::int64_t, const step_result<Real>& r) { states.push_back(r.state); });
  return states;
}

// For each threshold, the first impact n >= 1 at which |tau_a(n) - tau_b(n)| exceeds it, the
// difference taken in Reference (the more precise type: a's phase is converted exactly). An
// impact that only one orbit reached (the other ended earlier) counts as parted, since the two
// are then different motions. nullopt: every impact both computed agrees within the threshold
// and both have the same length.
template <real_number Real, real_number Reference>
std::vector<std::optional<std::int64_t>> first_divergence(const std::vector<impact_state<Real>>& a,
                                                          const std::vector<impact_state<Reference>>& b,
                                                          const std::vector<double>& thresholds) {
  using std::abs;
  std::vector<std::optional<std::int64_t>> first(thresholds.size());
  const std::size_t common = std::min(a.size(), b.size());
  for (std::size_t n = 1; n < common; ++n) {
    const Reference d = abs(convert_real<Reference>(a[n].tau) - b[n].tau);
    for (std::size_t t = 0; t < thresholds.size(); ++t) {
      if (!first[t] && d > Reference(thresholds[t])) first[t] = static_cast<std::int64_t>(n);
    }
  }
  if (a.size() != b.size() && common > 0) {
    for (std::optional<std::int64_t>& f : first) {
      if (!f) f = static_cast<std::int64_t>(common);
    }
  }
  return first;
}

}  // namespace chatter
