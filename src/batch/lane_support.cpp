// The scalar side of the lanes: their model, the scalar steps they hand back, and the choice
// between the lanes and the scalar iteration.
#include <cmath>
#include <string>
#include <string_view>

#include "chatter/batch/lane_orbits.hpp"
#include "chatter/counted_map.hpp"
#include "chatter/error.hpp"
#include "chatter/model/flight.hpp"
#include "lane_model.hpp"

namespace chatter {

namespace detail {

void set_lane(lane_model& model, int i, const zeno_map<double>& z, direction d) {
  const impact_map<double>& m = z.map();
  const flight_constants<double>& k = m.constants();
  const phase_geometry<double>& g = m.phases();
  model.kappa.v[i] = k.kappa;
  model.r.v[i] = m.params().r();
  model.kappa_over_pi.v[i] = k.kappa_over_pi;
  model.kappa_over_two_pi_sq.v[i] = k.kappa_over_two_pi_sq;
  model.sqrt_kappa_over_pi.v[i] = k.sqrt_kappa_over_pi;
  model.taylor_step_limit.v[i] = k.taylor_step_limit;
  model.cancellation_floor.v[i] = k.cancellation_floor;
  for (int j = 0; j < 5; ++j) model.taylor_factors[j].v[i] = k.taylor_factors[static_cast<std::size_t>(j)];
  model.lifts_off.v[i] = g.lifts_off;
  model.tau_d.v[i] = g.tau_d;
  model.tau_a.v[i] = g.tau_a;
  model.lift_off_length.v[i] = g.lift_off_length;
  model.sticking_length.v[i] = g.sticking_length;
  model.sin_boundary.v[i] = g.sin_boundary;
  model.cos_detachment.v[i] = g.cos_detachment;
  model.resolvable.v[i] = m.resolvable();
  model.uses_tail.v[i] = z.policy() != zeno_policy::underflow;
  model.backward.v[i] = d == direction::backward;
  model.maps[i] = &z;
  const sin_series<double>& series = sin_series_coefficients<double>();
  if (series.c.size() > lane_model::max_series_terms) throw error("internal: the lanes' sine series is too short");
  model.series_terms = static_cast<int>(series.c.size());
  for (std::size_t j = 0; j < series.c.size(); ++j) {
    model.series_c[j] = series.c[j];
    model.series_exact_below[j] = series.exact_below[j];
  }
}

namespace {

// The map a lane_orbit iterates: z forward, P^-1 of z.map() backward.
struct orbit_map {
  const zeno_map<double>* z;
  direction d;
  step_result<double> operator()(const impact_state<double>& x) const {
    return d == direction::forward ? (*z)(x) : z->map().backward(x);
  }
};

}  // namespace

step_result<double> scalar_step(const zeno_map<double>& z, direction d, const impact_state<double>& x) {
  return orbit_map{&z, d}(x);
}

bool takes_chattering_tail(const zeno_map<double>& z, const impact_state<double>& x) {
  return chattering_tail(z.params(), x) > 0.0;
}

bool pass_lane_cycles(cycle_watch<double>& watch, std::int64_t last_passable, std::int64_t& n, double& periods,
                      const impact_state<double>& x) {
  return pass_repeated_cycles(watch, last_passable, n, periods, x);
}

namespace {

// The same results on the scalar iteration.
void scalar_orbits(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out) {
  for (std::int64_t i = 0; i < count; ++i) {
    const lane_orbit& o = orbits[i];
    out.kept_count[i] = 0;
    std::int64_t computed = 0;
    const orbit_map map{o.map, o.dir};
    out.ends[i] = iterate_periodic_after<double>(counted_map<orbit_map>{&map, &computed}, o.start, out.after, o.steps,
                                                 [&](std::int64_t n, const step_result<double>& r) {
                                                   if (n <= out.after + out.slots) {
                                                     out.kept[i * out.slots + out.kept_count[i]++] = r;
                                                   }
                                                 });
    if (out.computed != nullptr) out.computed[i] = computed;
    if (out.scalar != nullptr) out.scalar[i] = computed;
  }
}

}  // namespace
}  // namespace detail

std::string_view to_string(lane_isa isa) {
  switch (isa) {
    case lane_isa::none:
      return "none";
    case lane_isa::x86_64_v3:
      return "x86-64-v3";
    case lane_isa::x86_64_v4:
      return "x86-64-v4";
  }
  return "?";
}

bool runs_lanes(lane_isa isa) {
#if defined(CHATTER_HAVE_LANES_X86_64)
  // pi and 2 pi as the lanes write them (lane_map.hpp).
  static const bool constants_agree = pi<double>() == 0x1.921fb54442d18p+1 && two_pi<double>() == 0x1.921fb54442d18p+2;
  // The levels by their features (clang knows no level names here): of x86-64-v3 those clang can
  // ask for, as F16C, LZCNT and MOVBE came with every processor that has these.
  static const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                         __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
  static const bool v4 = v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                         __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
                         __builtin_cpu_supports("avx512vl");
  switch (isa) {
    case lane_isa::none:
      return true;
    case lane_isa::x86_64_v3:
      return constants_agree && v3;
    case lane_isa::x86_64_v4:
      return constants_agree && v4;
  }
  return false;
#else
  return isa == lane_isa::none;
#endif
}

lane_isa widest_lanes() {
  for (lane_isa isa : {lane_isa::x86_64_v4, lane_isa::x86_64_v3}) {
    if (runs_lanes(isa)) return isa;
  }
  return lane_isa::none;
}

bool lane_orbits_available() { return widest_lanes() != lane_isa::none; }

void lane_orbits(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out, lane_isa isa) {
  if (!runs_lanes(isa)) {
    throw error("this processor does not run the lanes built for " + std::string(to_string(isa)));
  }
#if defined(CHATTER_HAVE_LANES_X86_64)
  if (isa == lane_isa::x86_64_v4) return detail::lane_orbits_x86_64_v4(count, orbits, out);
  if (isa == lane_isa::x86_64_v3) return detail::lane_orbits_x86_64_v3(count, orbits, out);
#endif
  detail::scalar_orbits(count, orbits, out);
}

void lane_orbits(std::int64_t count, const lane_orbit* orbits, const lane_orbit_outputs& out) {
  lane_orbits(count, orbits, out, widest_lanes());
}

}  // namespace chatter
