// The brute-force diagram of Fig. 5 in double, on one thread: the scalar iteration against the
// SIMD lanes (batch/lane_orbits.hpp), beside one dependent libm sincos timed in the same run.
// A slice of the full figure: 40 kappas of 0.3:2.2 (every 25th of its 1000), 10 starts, 10000
// transient impacts and 10 recorded, r = 0.8, zeno resolve.
//  - fig5_slice: the diagram; items/s are the figure's impacts (10010 a start) per second, of
//    which the orbits that settle exactly on a cycle pass over the rest of their transient
//    (cycle_watch.hpp); the counter `computed` is the number of steps that remain.
//  - fig5_slice_every_step: the same orbits with every step taken, the engines' own speed.
//
// Run: build/bin/bench_brute_force   (Release build; docs/performance.md has the figures)
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "chatter/analysis/brute_force.hpp"
#include "chatter/counted_map.hpp"
#include "dependent_sincos.hpp"

namespace {

using namespace chatter;

brute_force_settings<double> slice_settings() {
  brute_force_settings<double> s;
  s.kappa = linear_grid<double>{0.3, 2.2, 40};
  s.r = 0.8;
  s.transient = 10000;
  s.record = 10;
  s.initial_conditions = 10;
  s.zeno = zeno_policy::resolve;
  return s;
}

std::vector<zeno_map<double>> slice_maps(const brute_force_settings<double>& s) {
  std::vector<zeno_map<double>> maps;
  for (std::int64_t k = 0; k < s.kappa.n; ++k) {
    maps.emplace_back(impact_map<double>{parameters<double>(s.kappa[k], s.r)}, s.zeno);
  }
  return maps;
}

// The steps the diagram takes: its orbits with the transient hidden, on the scalar iteration.
std::int64_t computed_steps(const brute_force_settings<double>& s) {
  const std::vector<zeno_map<double>> maps = slice_maps(s);
  std::int64_t steps = 0;
  for (const zeno_map<double>& z : maps) {
    for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
      iterate_periodic_after<double>(counted_zeno_map<double>{&z, &steps}, brute_force_initial_condition(s, ic),
                                     s.transient, s.transient + s.record,
                                     [](std::int64_t, const step_result<double>&) {});
    }
  }
  return steps;
}

void fig5_slice(benchmark::State& state) {
  brute_force_settings<double> s = slice_settings();
  s.lanes = state.range(0) != 0;
  if (s.lanes && !lane_orbits_available()) {
    state.SkipWithError("this processor runs no lanes");
    return;
  }
  std::int64_t impacts = 0;
  for (auto _ : state) {
    const brute_force_diagram<double> d = brute_force(s, sweep_workers{1}, [](std::int64_t, std::int64_t) {});
    benchmark::DoNotOptimize(d.points.data());
    impacts = 0;
    for (const diagram_point<double>& p : d.points) impacts += p.flight_time > 0 ? 1 : 0;
  }
  state.counters["recorded_flights"] = static_cast<double>(impacts);
  state.counters["computed"] = static_cast<double>(computed_steps(s));
  state.SetItemsProcessed(state.iterations() * s.kappa.n * s.initial_conditions * (s.transient + s.record));
}

// range 0: the scalar iteration (0), or the lanes of x86-64-v3 (3) or v4 (4).
void fig5_slice_every_step(benchmark::State& state) {
  const brute_force_settings<double> s = slice_settings();
  const bool lanes = state.range(0) != 0;
  const lane_isa isa = state.range(0) == 3 ? lane_isa::x86_64_v3 : lane_isa::x86_64_v4;
  if (lanes && !runs_lanes(isa)) {
    state.SkipWithError("this processor does not run these lanes");
    return;
  }
  const std::vector<zeno_map<double>> maps = slice_maps(s);
  std::vector<lane_orbit> orbits;
  for (const zeno_map<double>& z : maps) {
    for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
      orbits.push_back({&z, brute_force_initial_condition(s, ic), s.transient + s.record});
    }
  }
  const auto count = static_cast<std::int64_t>(orbits.size());
  std::vector<step_result<double>> kept(orbits.size());
  std::vector<std::int64_t> kept_count(orbits.size());
  std::vector<orbit_end<double>> ends(orbits.size());
  std::int64_t steps = 0;
  for (auto _ : state) {
    steps = 0;
    if (lanes) {
      // Nothing hidden (the first step kept): every step is taken.
      lane_orbits(count, orbits.data(), {0, 1, kept.data(), kept_count.data(), ends.data()}, isa);
      for (const orbit_end<double>& e : ends) steps += e.steps;
    } else {
      for (std::size_t i = 0; i < orbits.size(); ++i) {
        ends[i] = iterate_periodic<double>(*orbits[i].map, orbits[i].start, orbits[i].steps,
                                           [](std::int64_t, const step_result<double>&) {});
        steps += ends[i].steps;
      }
    }
    benchmark::DoNotOptimize(ends.data());
  }
  state.counters["steps"] = static_cast<double>(steps);
  state.SetItemsProcessed(state.iterations() * steps);
}

BENCHMARK(dependent_sincos);
BENCHMARK(fig5_slice)->ArgName("lanes")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(fig5_slice_every_step)->ArgName("lanes")->Arg(0)->Arg(4)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
