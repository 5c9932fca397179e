// The impact map P over balls at 100, 1000 and 5000 digits: one impact of the detachment
// trajectory at kappa = 1.8, r = 0.8 (its first 20 impacts, which no precision here loses),
// against one arb sin_cos at the same precision, the floor of any evaluation.
#include <benchmark/benchmark.h>

#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/chatter.hpp"

namespace {

using chatter::ball;

void ball_impacts(benchmark::State& state) {
  const chatter::precision_scope<ball> scope(static_cast<unsigned>(state.range(0)));
  const chatter::impact_map<ball> map{chatter::parameters<ball>(ball::from_decimal("1.8"), ball::from_decimal("0.8"))};
  constexpr int impacts = 20;
  for (auto _ : state) {
    chatter::impact_state<ball> x = chatter::resting_before_detachment<ball>();
    for (int i = 0; i < impacts; ++i) x = map.forward(x).state;
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations() * impacts);
  state.counters["us_per_impact"] =
      benchmark::Counter(static_cast<double>(state.iterations() * impacts),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

void ball_sin_cos(benchmark::State& state) {
  const chatter::precision_scope<ball> scope(static_cast<unsigned>(state.range(0)));
  ball x = ball::from_decimal("0.3183098861837906715377675267450287240689");
  ball s;
  ball c;
  for (auto _ : state) {
    chatter::sin_cos_pi(x, s, c);
    x = chatter::point_estimate(ball(s + ball(1) / 8));
  }
}

}  // namespace

BENCHMARK(ball_impacts)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);
BENCHMARK(ball_sin_cos)->Arg(100)->Arg(1000)->Arg(5000)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
