#pragma once
// Many independent orbits of zeno_map<double> (or of P^-1) at once, on SIMD lanes (eight doubles:
// one AVX-512 register, or two AVX2 ones), for sweeps: each orbit is iterate_periodic's, bit for
// bit (steps the lanes do not take themselves go to the scalar map), whatever the number, grouping
// and directions of the orbits and the instruction set.
// tests/batch/lane_orbits_test.cpp compares them with the scalar iteration.
#include <cstdint>
#include <string_view>

#include "chatter/accumulation.hpp"
#include "chatter/iterate.hpp"

namespace chatter {

// One orbit: its map (which must outlive the run), start and number of steps. A backward orbit
// iterates P^-1 of map->map(), the pure map (no accumulation policy applies backwards).
struct lane_orbit {
  const zeno_map<double>* map;
  impact_state<double> start;
  std::int64_t steps;
  direction dir = direction::forward;
};

// Where the orbits' results go: orbit i keeps its steps n = after + 1 .. after + slots (absolute
// phases, as iterate_periodic_after's observer sees them) in kept[i * slots ...], their number in
// kept_count[i] (fewer if the orbit ended early), and its orbit_end in ends[i]. Steps 1 .. after
// are hidden, so the cycles among them that an orbit repeats exactly are passed over. If
// `computed` is given, computed[i] is the number of orbit i's steps that the map took, the others
// having been passed over: the same as on the scalar iteration. If `scalar` is given, scalar[i]
// is the number of those computed steps that the scalar map took (all of them without the lanes).
struct lane_orbit_outputs {
  std::int64_t after;
  std::int64_t slots;
  step_result<double>* kept;
  std::int64_t* kept_count;
  orbit_end<double>* ends;
  std::int64_t* computed = nullptr;
  std::int64_t* scalar = nullptr;
};

// The instruction sets the lanes are built for; none stands for the scalar iteration.
enum class lane_isa { none, x86_64_v3, x86_64_v4 };
std::string_view to_string(lane_isa isa);

// Whether this processor runs the lanes built for isa (x86-64-v3: AVX2, FMA, BMI1 and 2;
// x86-64-v4: AVX-512 F, BW, CD, DQ and VL besides). none: always.
bool runs_lanes(lane_isa isa);
// The widest lanes this processor runs, none if it runs neither.
lane_isa widest_lanes();
// Whether it runs any (widest_lanes() is not none). Elsewhere lane_orbits takes the scalar
// iteration, with the same results.
bool lane_orbits_available();

// The orbits on the widest lanes this processor runs.
void lane_orbits(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out);
// The same on the lanes of isa (which runs_lanes must allow: else chatter::error), for tests and
// benchmarks; the results do not depend on it.
void lane_orbits(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out, lane_isa isa);

}  // namespace chatter
