#pragma once
// The lanes' run of many orbits, for the instruction set of the unit that includes it
// (CHATTER_LANES_TARGET, lane_orbits_x86_64_v3.cpp and lane_orbits_x86_64_v4.cpp).
#include <cmath>
#include <cstdint>

#include "lane_map.hpp"

namespace chatter::detail {

namespace CHATTER_LANES_TARGET {

// Each lane follows one orbit as iterate_periodic_after does (the map sees the reduced phase,
// whole periods are counted apart, exact cycles among the hidden steps are passed over) and takes
// the next orbit when its own ends.
inline void run(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out) {
  struct lane {
    std::int64_t orbit = -1;  // -1: idle
    std::int64_t n = 0;       // steps taken
    double periods = 0;
    std::int64_t last_passable = 0;  // the hidden steps still watched for a cycle: up to this one
    cycle_watch<double> watch{};
    std::int64_t computed = 0;  // steps the map took
    std::int64_t scalar = 0;    // of which the scalar map took
  };
  lane lanes[lane_count];
  lane_model model{};
  lane_double tau = splat(0.0);
  lane_double w = splat(0.0);
  lane_mask live = splat_mask(false);
  std::int64_t next = 0;
  // Before step n of lane i's orbit: its watch for a cycle among the hidden steps.
  auto watch_before = [&](lane& l, std::int64_t n, int i) {
    if (n > l.last_passable) return;
    if (!pass_lane_cycles(l.watch, l.last_passable, n, l.periods, {tau[i], w[i]})) l.last_passable = 0;
    l.n = n - 1;
  };
  auto end_orbit = [&](int i, const orbit_end<double>& e) {
    out.ends[lanes[i].orbit] = e;
    if (out.computed != nullptr) out.computed[lanes[i].orbit] = lanes[i].computed;
    if (out.scalar != nullptr) out.scalar[lanes[i].orbit] = lanes[i].scalar;
    lanes[i].orbit = -1;
    live.set(i, false);
  };
  auto refill = [&](int i) {
    while (lanes[i].orbit < 0 && next < count) {
      const std::int64_t id = next++;
      const lane_orbit& o = orbits[id];
      // (No std::min here: this unit must not emit shared templates, tests/batch.)
      lanes[i] = {id, 0, std::floor(o.start.tau), out.after < o.steps - 1 ? out.after : o.steps - 1};
      out.kept_count[id] = 0;
      if (o.steps <= 0) {
        end_orbit(i, {o.start, 0, event::flight});
        continue;
      }
      // A lane that takes the next orbit of the same map keeps its model (sweeps of one step
      // from many states).
      if (model.maps[i] != o.map || model.backward.v[i] != (o.dir == direction::backward)) {
        set_lane(model, i, *o.map, o.dir);
      }
      tau[i] = o.start.tau - lanes[i].periods;
      w[i] = o.start.w;
      live.set(i, true);
      watch_before(lanes[i], 1, i);  // the marks of iterate_periodic_after, from the state before step 1
    }
  };
  for (int i = 0; i < lane_count; ++i) refill(i);
  while (any(live)) {
    const lane_step s = zeno_step(model, tau, w, live);
    for (int i = 0; i < lane_count; ++i) {
      if (!live.test(i)) continue;
      lane& l = lanes[i];
      const impact_state<double> x{tau[i], w[i]};
      const bool handed_back = s.fallback.test(i);
      step_result<double> r =
          handed_back ? scalar_step(*model.maps[i], orbits[l.orbit].dir, x)
                      : step_result<double>{
                            {s.tau[i], s.w[i]}, event::flight, s.flight_time[i], static_cast<int>(s.evaluations[i])};
      ++l.n;
      ++l.computed;
      if (handed_back) ++l.scalar;
      if (r.what == event::rest || r.what == event::escape || r.what == event::undecided) {
        end_orbit(i, {{l.periods + x.tau, x.w}, l.n - 1, r.what, r.reason});
        refill(i);
        continue;
      }
      const double whole = std::floor(r.state.tau);
      l.periods += whole;
      tau[i] = r.state.tau - whole;
      w[i] = r.state.w;
      r.state = {l.periods + tau[i], w[i]};
      if (l.n > out.after && l.n <= out.after + out.slots) {
        out.kept[l.orbit * out.slots + out.kept_count[l.orbit]++] = r;
      }
      if (r.what == event::stuck || l.n == orbits[l.orbit].steps) {
        end_orbit(i, {r.state, l.n, r.what});
        refill(i);
        continue;
      }
      watch_before(l, l.n + 1, i);
    }
  }
}

}  // namespace CHATTER_LANES_TARGET

}  // namespace chatter::detail
