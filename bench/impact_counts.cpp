// Instruction counts of the impact map on the benchmarks' workloads, for callgrind
// (scripts/bench-impact-map.sh), which counts only inside measured_steps
// (--toggle-collect='*measured_steps_entry*'), so that neither the set-up nor a benchmark library's
// loop enters, or for step_count, which counts the same by single-stepping (AVX-512 included):
//
//   impact_counts TYPE forward|backward KAPPA N
//
// The floating-point types: N states, every 50th of the double orbit from (0, 1) at r = 0.8
// under zeno underflow, converted to TYPE (exactly: they are doubles), and P (under underflow)
// or P^-1 applied once to each. The states are the same for every TYPE, which a type's own chaotic
// orbit would not be (its last bits move it into other chattering episodes); they are the double
// solver's, so a change of its last bits changes them too. The balls: the first N impacts of the
// detachment trajectory at kappa = 1.8, as bench_ball_map, P or then P^-1 on each state reached.
// TYPE: double (the scalar map's build this processor runs by default), double-baseline (its
// baseline build), long-double, quad, mpfr50, ball100, ball1000, or lanes-v3 and lanes-v4: the
// double states as orbits of one step on the SIMD lanes of x86-64-v3 or v4
// (batch/lane_orbits.hpp; valgrind runs only the first). Instructions per impact: the count / N.
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/batch/lane_orbits.hpp"
#include "chatter/chatter.hpp"

namespace {

using namespace chatter;

constexpr long stride = 50;

template <real_number Real>
std::vector<impact_state<Real>> sampled_states(double kappa, long n) {
  const zeno_map<double> plain{impact_map<double>{parameters<double>(kappa, 0.8)}, zeno_policy::underflow};
  std::vector<impact_state<Real>> states;
  states.reserve(static_cast<std::size_t>(n));
  impact_state<double> x{0, 1};
  for (long i = 0; i < n * stride; ++i) {
    x = plain(x).state;
    if (i % stride == stride - 1) states.push_back({Real(x.tau), Real(x.w)});
  }
  return states;
}

// The balls' workload: consecutive impacts of P.
std::vector<impact_state<ball>> ball_orbit(const impact_map<ball>& map, impact_state<ball> x, long n) {
  std::vector<impact_state<ball>> orbit;
  orbit.reserve(static_cast<std::size_t>(n));
  for (long i = 0; i < n; ++i) orbit.push_back(x = map.forward(x).state);
  return orbit;
}

// What callgrind counts: everything below measured_steps_entry. It calls the work through a
// pointer, so that no part of the work is compiled into it: callgrind's toggle would switch off
// in a split-off cold part of a function whose name matched as well.
template <class Work>
int call_work(void* work) {
  return (*static_cast<Work*>(work))();
}
#if defined(__clang__)
[[gnu::noinline]]
#else
[[gnu::noipa]]  // nor cloned for its constant pointer
#endif
int measured_steps_entry(int (*call)(void*), void* work) {
  return call(work);
}
// Under step_count (CHATTER_STEP_MARKS set), SIGTRAPs before and after mark the work to count.
template <class Work>
int measured_steps(Work&& work) {
  const bool marks = std::getenv("CHATTER_STEP_MARKS") != nullptr;
  if (marks) std::raise(SIGTRAP);
  const int out = measured_steps_entry(&call_work<std::remove_reference_t<Work>>, &work);
  if (marks) std::raise(SIGTRAP);
  return out;
}

// The events of one step from each state (summed, so that no step is optimised away).
template <real_number Real, class Step>
int step_each(const std::vector<impact_state<Real>>& states, Step&& step) {
  int events = 0;
  for (const impact_state<Real>& x : states) events += static_cast<int>(step(x).what);
  return events;
}

int report(std::size_t states, int events) {
  std::printf("states=%zu events=%d\n", states, events);  // printed, so that no step is optimised away
  return 0;
}

int usage() {
  std::fputs(
      "usage: impact_counts double|double-baseline|long-double|quad|mpfr50|ball100|ball1000|lanes-v3|lanes-v4 "
      "forward|backward KAPPA "
      "N\n",
      stderr);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) return usage();
  const std::string_view type = argv[1];
  const std::string_view direction = argv[2];
  if (direction != "forward" && direction != "backward") return usage();
  const bool backward = direction == "backward";
  const std::string kappa = argv[3];
  char* end = nullptr;
  const double kappa_value = std::strtod(argv[3], &end);
  if (end == argv[3] || *end != '\0' || !(kappa_value > 0 && kappa_value < 1e12)) {
    std::fprintf(stderr, "error: KAPPA '%s' must be a number in (0, 1e12)\n", argv[3]);
    return 2;
  }
  const long impacts = std::strtol(argv[4], &end, 10);
  if (end == argv[4] || *end != '\0' || impacts < 0 || impacts > 100000000) {
    std::fprintf(stderr, "error: N '%s' must be a whole number from 0 to 1e8\n", argv[4]);
    return 2;
  }
  auto floating = [&]<class Real>() {
    const std::vector<impact_state<Real>> states = sampled_states<Real>(kappa_value, impacts);
    const impact_map<Real> map{parameters<Real>(Real(kappa_value), Real(0.8))};
    const zeno_map<Real> plain{map, zeno_policy::underflow};
    const int events = measured_steps([&] {
      return backward ? step_each(states, [&](const impact_state<Real>& x) { return map.backward(x); })
                      : step_each(states, [&](const impact_state<Real>& x) { return plain(x); });
    });
    return report(states.size(), events);
  };
  auto on_balls = [&](unsigned digits) {
    const precision_scope<ball> scope(digits);
    const impact_map<ball> map{parameters<ball>(ball::from_decimal(kappa), ball::from_decimal("0.8"))};
    if (!backward) {
      std::vector<impact_state<ball>> orbit;
      measured_steps([&] {
        orbit = ball_orbit(map, resting_before_detachment<ball>(), impacts);
        return 0;
      });
      return report(orbit.size(), 0);
    }
    const std::vector<impact_state<ball>> orbit = ball_orbit(map, resting_before_detachment<ball>(), impacts);
    return report(orbit.size(), measured_steps([&] {
                    return step_each(orbit, [&](const impact_state<ball>& x) { return map.backward(x); });
                  }));
  };
  auto on_lanes = [&](lane_isa isa) {
    if (!runs_lanes(isa)) {
      std::fprintf(stderr, "error: this processor (or valgrind) does not run the lanes of %s\n",
                   std::string(to_string(isa)).c_str());
      return 2;
    }
    const std::vector<impact_state<double>> states = sampled_states<double>(kappa_value, impacts);
    const zeno_map<double> plain{impact_map<double>{parameters<double>(kappa_value, 0.8)}, zeno_policy::underflow};
    std::vector<lane_orbit> orbits;
    orbits.reserve(states.size());
    for (const impact_state<double>& x : states) {
      orbits.push_back({&plain, x, 1, backward ? direction::backward : direction::forward});
    }
    std::vector<step_result<double>> kept(states.size());
    std::vector<std::int64_t> kept_count(states.size());
    std::vector<orbit_end<double>> ends(states.size());
    const int events = measured_steps([&] {
      lane_orbits(static_cast<std::int64_t>(orbits.size()), orbits.data(),
                  {0, 1, kept.data(), kept_count.data(), ends.data()}, isa);
      int sum = 0;
      for (const step_result<double>& r : kept) sum += static_cast<int>(r.what);
      return sum;
    });
    return report(states.size(), events);
  };
  if (type == "double") return floating.operator()<double>();
  if (type == "double-baseline") {
    use_scalar_map_isa(scalar_isa::baseline);
    return floating.operator()<double>();
  }
  if (type == "lanes-v3") return on_lanes(lane_isa::x86_64_v3);
  if (type == "lanes-v4") return on_lanes(lane_isa::x86_64_v4);
  if (type == "long-double") return floating.operator()<long double>();
  if (type == "quad") return floating.operator()<quad>();
  if (type == "mpfr50") return floating.operator()<mpfr50>();
  if (type == "ball100") return on_balls(100);
  if (type == "ball1000") return on_balls(1000);
  return usage();
}
