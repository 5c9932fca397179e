// The brute-force diagram of Fig. 5 in double, on one thread: the scalar iteration against the
// SIMD lanes (batch/lane_orbits.hpp), beside one dependent libm sincos timed in the same run.
// A slice of the full figure: 40 kappas of 0.3:2.2 (every 25th of its 1000), 10 starts, 10000
// transient impacts and 10 recorded, r = 0.8, zeno resolve; items/s are impacts taken per second.
//
// Run: build/bin/bench_brute_force   (Release build; docs/performance.md has the figures)
#include <cstdint>

#include <benchmark/benchmark.h>

#include "chatter/analysis/brute_force.hpp"
#include "dependent_sincos.hpp"

namespace {

using namespace chatter;

void fig5_slice(benchmark::State& state) {
  brute_force_settings<double> s;
  s.kappa = linear_grid<double>{0.3, 2.2, 40};
  s.r = 0.8;
  s.transient = 10000;
  s.record = 10;
  s.initial_conditions = 10;
  s.zeno = zeno_policy::resolve;
  s.lanes = state.range(0) != 0;
  if (s.lanes && !lane_orbits_available()) {
    state.SkipWithError("this processor has no x86-64-v4 lanes");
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
  state.SetItemsProcessed(state.iterations() * s.kappa.n * s.initial_conditions * (s.transient + s.record));
}

BENCHMARK(dependent_sincos);
BENCHMARK(fig5_slice)->ArgName("lanes")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
