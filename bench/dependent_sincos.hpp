#pragma once
// The unit the speed targets are stated in: a chain of libm sincos calls, each on an argument
// formed from the previous results (as the impacts of an orbit are), timed in the same run as
// what it measures, so that the noise of a shared machine cancels in the ratio.
#include <cmath>

#include <benchmark/benchmark.h>

inline void dependent_sincos(benchmark::State& state) {
  double x = 0.3;
  for (auto _ : state) {
    const double s = std::sin(x);
    const double c = std::cos(x);  // GCC fuses the pair into one sincos call
    x = 0.25 + 0.5 * (s * c);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}
