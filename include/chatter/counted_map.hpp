#pragma once
// A zeno_map whose steps are counted: a zeno_dynamics (iterate.hpp) like the map it wraps, for
// callers that say how many steps a computation took, or passed over (cycle_watch.hpp).
#include <cstdint>

#include "chatter/accumulation.hpp"

namespace chatter {

template <real_number Real>
struct counted_zeno_map {
  const zeno_map<Real>* map;  // must outlive this
  std::int64_t* steps;        // incremented by each step

  step_result<Real> operator()(const impact_state<Real>& x) const {
    ++*steps;
    return (*map)(x);
  }
  zeno_policy policy() const { return map->policy(); }
  const parameters<Real>& params() const { return map->params(); }
  const phase_geometry<Real>& phases() const { return map->phases(); }
};

}  // namespace chatter
