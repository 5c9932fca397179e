#pragma once
// What the lanes (lane_map.hpp) know of each lane's map, filled by the scalar code
// (lane_support.cpp): the batch translation units are built for another instruction set, and
// must not emit copies of the library's inline functions that the rest of the program could
// pick up (tests/batch: their symbols).
#include <cstdint>

#include "chatter/accumulation.hpp"
#include "chatter/batch/lane_orbits.hpp"

namespace chatter::detail {

// Lanes a batch unit advances together: eight doubles, one AVX-512 register or two AVX2 ones.
// (Sixteen or more, which the lanes support, measured slower in bench_brute_force: the searches'
// loops run for the slowest of more lanes, and the registers do not hold twice the values.)
inline constexpr int lane_count = 8;

// One double or one flag per lane, in memory (the batch units load them into registers).
struct alignas(64) lane_values {
  double v[lane_count];
};
struct lane_flags {
  bool v[lane_count];
};

// zeno_map<double>'s constants (flight_constants, phase_geometry, impact_map::resolvable), one
// lane each, and the series of (sin y - y) / y (flight.hpp), the same for all.
struct lane_model {
  lane_values kappa, r;
  lane_values kappa_over_pi, kappa_over_two_pi_sq, sqrt_kappa_over_pi, taylor_step_limit, cancellation_floor;
  lane_values taylor_factors[5];
  lane_flags lifts_off;
  lane_values tau_d, tau_a, lift_off_length, sticking_length, sin_boundary, cos_detachment;
  lane_values resolvable;
  lane_flags uses_tail;  // the policy is resolve or stall: deep chattering ends in the tail
  lane_flags backward;   // the lane steps with P^-1
  const zeno_map<double>* maps[lane_count];
  static constexpr int max_series_terms = 8;
  int series_terms;
  double series_c[max_series_terms];
  double series_exact_below[max_series_terms];
};

// Lane i takes the model of z, stepping in direction d.
void set_lane(lane_model& model, int i, const zeno_map<double>& z, direction d);
// The scalar map's step, for the lanes' fallback: z's, or P^-1 of z.map().
step_result<double> scalar_step(const zeno_map<double>& z, direction d, const impact_state<double>& x);
// Whether z takes the chattering tail from x (chattering_tail > 0).
bool takes_chattering_tail(const zeno_map<double>& z, const impact_state<double>& x);
// pass_repeated_cycles (cycle_watch.hpp) for a lane's orbit.
bool pass_lane_cycles(cycle_watch<double>& watch, std::int64_t last_passable, std::int64_t& n, double& periods,
                      const impact_state<double>& x);

// The lanes' run, compiled for x86-64-v3 and x86-64-v4 (lane_orbits_x86_64_v3.cpp, ..._v4.cpp).
void lane_orbits_x86_64_v3(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out);
void lane_orbits_x86_64_v4(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out);

}  // namespace chatter::detail
