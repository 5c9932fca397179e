// Throughput of P and P^-1 on the brute-force workload: r = 0.8, kappa = 1.1
// and 1.8, consecutive impacts from (tau, w) = (0, 1), in each precision, beside the unit
// the targets are stated in: one dependent libm sincos (each call's argument made from the
// last one's result, as the impacts of an orbit are), timed in the same run.
//
// The pure map P meets the accumulation points of chattering: velocities then
// fall like r^n. Here the orbit is iterated as a plain floating-point iteration
// does it, zeno_policy::underflow: once w is below the type's smallest normal
// number it counts as zero and the stick rule applies. Without that, double
// would sit at a subnormal false fixed point for good.
//
// The batched map in double: P and P^-1 on every state of the forward orbit, as steps of their
// own on the SIMD lanes (batch/lane_orbits.hpp), beside the scalar map on the same states.
//
// Run: build/bin/bench_impact_map   (Release build; docs/performance.md has the figures)
#include <cmath>
#include <limits>
#include <vector>

#include <benchmark/benchmark.h>

#include "chatter/batch/lane_orbits.hpp"
#include "chatter/chatter.hpp"
#include "dependent_sincos.hpp"

namespace {

using namespace chatter;

constexpr double r = 0.8;

// The same chain with chatter's sin(pi x), cos(pi x) in double (sin_cos_pi.hpp).
void dependent_sin_cos_pi(benchmark::State& state) {
  double x = 0.3;
  for (auto _ : state) {
    double s = 0;
    double c = 0;
    chatter::sin_cos_pi(x, s, c);
    x = 0.25 + 0.5 * (s * c);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}

// The forward orbit from (0, 1): each impact depends on the previous one.
template <real_number Real>
void forward_orbit(benchmark::State& state) {
  const Real kappa = Real(static_cast<double>(state.range(0)) / 1000);
  const std::int64_t impacts = state.range(1);
  const zeno_map<Real> plain{impact_map<Real>{parameters<Real>(kappa, Real(r))}, zeno_policy::underflow};
  for (auto _ : state) {
    impact_state<Real> x{Real(0), Real(1)};
    for (std::int64_t n = 0; n < impacts; ++n) x = plain(x).state;
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations() * impacts);
}

// The states of the forward orbit from (0, 1) under zeno_policy::underflow.
template <real_number Real>
std::vector<impact_state<Real>> orbit_states(const zeno_map<Real>& plain, std::int64_t impacts) {
  std::vector<impact_state<Real>> orbit;
  orbit.reserve(static_cast<std::size_t>(impacts));
  impact_state<Real> x{Real(0), Real(1)};
  for (std::int64_t n = 0; n < impacts; ++n) orbit.push_back(x = plain(x).state);
  return orbit;
}

// P^-1 applied to every state of that forward orbit (which it maps back onto the orbit).
template <real_number Real>
void backward_of_orbit(benchmark::State& state) {
  const Real kappa = Real(static_cast<double>(state.range(0)) / 1000);
  const std::int64_t impacts = state.range(1);
  const impact_map<Real> map{parameters<Real>(kappa, Real(r))};
  const std::vector<impact_state<Real>> orbit = orbit_states(zeno_map<Real>{map, zeno_policy::underflow}, impacts);
  for (auto _ : state) {
    for (const impact_state<Real>& y : orbit) benchmark::DoNotOptimize(map.backward(y));
  }
  state.SetItemsProcessed(state.iterations() * impacts);
}

// forward_orbit<double> on the scalar map's baseline build (chatter/scalar_isa.hpp), to set beside
// the build this processor runs by default: the same bits, other instructions.
void forward_orbit_baseline(benchmark::State& state) {
  const scalar_isa before = scalar_map_isa();
  use_scalar_map_isa(scalar_isa::baseline);
  forward_orbit<double>(state);
  use_scalar_map_isa(before);
}

// P applied to every state of that orbit, each step on its own (no step waits on another).
void forward_of_orbit(benchmark::State& state) {
  const zeno_map<double> plain{impact_map<double>{parameters<double>(static_cast<double>(state.range(0)) / 1000, r)},
                               zeno_policy::underflow};
  const std::vector<impact_state<double>> orbit = orbit_states(plain, state.range(1));
  for (auto _ : state) {
    for (const impact_state<double>& y : orbit) benchmark::DoNotOptimize(plain(y));
  }
  state.SetItemsProcessed(state.iterations() * state.range(1));
}

// The same steps, P (range 2 = 0) or P^-1 (1), on the lanes of x86-64-v3 (range 3 = 3) or v4 (4):
// one orbit of one step from each state. The counter `scalar` is the share of the steps that the
// lanes hand to the scalar map.
void lanes_of_orbit(benchmark::State& state) {
  const lane_isa isa = state.range(3) == 3 ? lane_isa::x86_64_v3 : lane_isa::x86_64_v4;
  if (!runs_lanes(isa)) {
    state.SkipWithError("this processor does not run these lanes");
    return;
  }
  const zeno_map<double> plain{impact_map<double>{parameters<double>(static_cast<double>(state.range(0)) / 1000, r)},
                               zeno_policy::underflow};
  const std::int64_t impacts = state.range(1);
  const direction dir = state.range(2) == 0 ? direction::forward : direction::backward;
  std::vector<lane_orbit> orbits;
  for (const impact_state<double>& y : orbit_states(plain, impacts)) orbits.push_back({&plain, y, 1, dir});
  const auto n = static_cast<std::size_t>(impacts);
  std::vector<step_result<double>> kept(n);
  std::vector<std::int64_t> kept_count(n);
  std::vector<orbit_end<double>> ends(n);
  std::vector<std::int64_t> computed(n);
  std::vector<std::int64_t> scalar(n);
  for (auto _ : state) {
    lane_orbits(impacts, orbits.data(),
                {0, 1, kept.data(), kept_count.data(), ends.data(), computed.data(), scalar.data()}, isa);
    benchmark::DoNotOptimize(kept.data());
  }
  std::int64_t handed_back = 0;
  for (const std::int64_t s : scalar) handed_back += s;
  state.counters["scalar"] = static_cast<double>(handed_back) / static_cast<double>(impacts);
  state.SetItemsProcessed(state.iterations() * impacts);
}

constexpr std::int64_t million = 1000000;

BENCHMARK(dependent_sincos);
BENCHMARK(dependent_sin_cos_pi);
BENCHMARK(forward_orbit<double>)->Args({1100, million})->Args({1800, million})->Unit(benchmark::kMillisecond);
BENCHMARK(forward_orbit_baseline)->Args({1100, million})->Args({1800, million})->Unit(benchmark::kMillisecond);
BENCHMARK(backward_of_orbit<double>)->Args({1100, million})->Args({1800, million})->Unit(benchmark::kMillisecond);
BENCHMARK(forward_of_orbit)->Args({1100, million})->Args({1800, million})->Unit(benchmark::kMillisecond);
BENCHMARK(lanes_of_orbit)
    ->ArgNames({"kappa", "impacts", "backward", "level"})
    ->ArgsProduct({{1100, 1800}, {million}, {0, 1}, {4, 3}})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(forward_orbit<long double>)
    ->Args({1100, million})
    ->Args({1800, million})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(backward_of_orbit<long double>)
    ->Args({1100, million})
    ->Args({1800, million})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(forward_orbit<quad>)
    ->Args({1100, million})
    ->Args({1800, million})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(backward_of_orbit<quad>)
    ->Args({1100, million})
    ->Args({1800, million})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(forward_orbit<mpfr50>)
    ->Args({1100, million})
    ->Args({1800, million})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(backward_of_orbit<mpfr50>)
    ->Args({1100, million})
    ->Args({1800, million})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
