#pragma once
// A map whose steps are counted, for callers that say how many steps a computation took, or
// passed over (cycle_watch.hpp): a discrete_map like the map it wraps, and a zeno_dynamics
// (iterate.hpp) where that is one.
#include <cstdint>

#include "chatter/accumulation.hpp"

namespace chatter {

// A map with the model beside its steps that a zeno_dynamics carries (iterate.hpp).
template <class Map>
concept zeno_model = requires(const Map& m) {
  m.policy();
  m.params();
  m.phases();
};

template <class Map>
struct counted_map {
  const Map* map;       // must outlive this
  std::int64_t* steps;  // incremented by each step

  template <real_number Real>
  step_result<Real> operator()(const impact_state<Real>& x) const {
    ++*steps;
    return (*map)(x);
  }
  // The model of a zeno_dynamics, forwarded.
  decltype(auto) policy() const requires zeno_model<Map> { return map->policy(); }
  decltype(auto) params() const requires zeno_model<Map> { return map->params(); }
  decltype(auto) phases() const requires zeno_model<Map> { return map->phases(); }
};

template <real_number Real>
using counted_zeno_map = counted_map<zeno_map<Real>>;

}  // namespace chatter
