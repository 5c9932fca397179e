// The C++ side of bench/python_speed.py: the loops the Python package runs, timed without Python,
// so that the script can report the binding's overhead as a ratio.
//
// orbit_resolve: chatter.orbit(1.8, 0.8, 0.0, 1.0, n=10**6), the orbit of P under
// zeno_policy::resolve through iterate_periodic, each step's tau, w, flight time, tail and event
// stored into columns as the binding stores them.
// forward_random_states: ImpactMap(1.8, 0.8).forward(tau, w) on 10^6 states, one step of P each,
// the states those of brute_force_initial_condition (seed 1, w0_max 5), which the script reads
// back through chatter.bifurcation(...).tau0, w0.
//
// Both write into fresh columns on every iteration, as a call from Python does: on this machine
// the first touch of fresh memory costs about 2.5 ms per MB (page faults in the VM), which for the
// 48 bytes of a <U12 event string is about 120 ns a row, some 40 % of a step of P.
//
// Run: build/bin/bench_python_baseline --benchmark_repetitions=5
#include <cstdint>
#include <vector>

#include <benchmark/benchmark.h>

#include "chatter/analysis/brute_force.hpp"
#include "chatter/chatter.hpp"

namespace {

using namespace chatter;

constexpr std::int64_t million = 1000000;

void orbit_resolve(benchmark::State& state) {
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  const zeno_map<double> forward(map, zeno_policy::resolve);
  const auto rows = static_cast<std::size_t>(million + 1);
  for (auto _ : state) {
    std::vector<double> tau(rows), w(rows), flight(rows);
    std::vector<std::int64_t> tail(rows);
    std::vector<event> events(rows);
    const orbit_end<double> end = iterate_periodic<double>(forward, impact_state<double>{0.0, 1.0}, million,
                                                           [&](std::int64_t j, const step_result<double>& s) {
                                                             const auto i = static_cast<std::size_t>(j);
                                                             tau[i] = s.state.tau;
                                                             w[i] = s.state.w;
                                                             flight[i] = s.flight_time;
                                                             tail[i] = s.tail_impacts;
                                                             events[i] = s.what;
                                                           });
    benchmark::DoNotOptimize(end);
    benchmark::DoNotOptimize(tau.data());
  }
  state.SetItemsProcessed(state.iterations() * million);
}

void forward_random_states(benchmark::State& state) {
  const impact_map<double> map(parameters<double>(1.8, 0.8));
  brute_force_settings<double> s{{1.8, 1.8, 1}, 0.8};
  const auto n = static_cast<std::size_t>(million);
  std::vector<impact_state<double>> states;
  states.reserve(n);
  for (std::int64_t ic = 0; ic < million; ++ic) states.push_back(brute_force_initial_condition(s, ic));
  for (auto _ : state) {
    std::vector<double> tau(n), w(n), flight(n);
    std::vector<event> events(n);
    for (std::size_t i = 0; i < n; ++i) {
      const step_result<double> r = map.step(states[i], direction::forward);
      tau[i] = r.state.tau;
      w[i] = r.state.w;
      flight[i] = r.flight_time;
      events[i] = r.what;
    }
    benchmark::DoNotOptimize(tau.data());
  }
  state.SetItemsProcessed(state.iterations() * million);
}

BENCHMARK(orbit_resolve)->Unit(benchmark::kMillisecond);
BENCHMARK(forward_random_states)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
