#pragma once
// The unit the speed targets are stated in: a chain of libm sincos calls, each on an argument
// formed from the previous results (as the impacts of an orbit are), timed in the same run as
// what it measures, so that the noise of a shared machine cancels in the ratio.
#include <cmath>
#include <cstdint>

#include <benchmark/benchmark.h>

// The chain runs in a function of its own that starts a page: the same loop inlined into the
// benchmark read 15 ns in one binary and 27 to 31 ns in others, with the same instructions at
// other addresses.
[[gnu::noinline, gnu::aligned(4096)]] inline double sincos_chain(double x, std::int64_t n) {
  for (; n > 0; --n) {
    const double s = std::sin(x);
    const double c = std::cos(x);  // GCC fuses the pair into one sincos call
    x = 0.25 + 0.5 * (s * c);
  }
  return x;
}

inline void dependent_sincos(benchmark::State& state) {
  constexpr std::int64_t batch = 1000;
  double x = 0.3;
  while (state.KeepRunningBatch(batch)) {
    x = sincos_chain(x, batch);
    benchmark::DoNotOptimize(x);
  }
  state.SetItemsProcessed(state.iterations());
}
