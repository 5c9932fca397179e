// The workloads of bench_impact_map and bench_ball_map as a plain program, for instruction
// counts under callgrind (scripts/bench-impact-map.sh), where a benchmark library's own loop
// would blur them:
//
//   impact_counts TYPE forward|backward KAPPA N
//
// forward: N impacts of P from (0, 1) at r = 0.8 (zeno underflow, as bench_impact_map), or for
// the balls the first N impacts of the detachment trajectory; backward: the same, then P^-1 on
// each state reached. TYPE: double, long-double, quad, mpfr50, ball100, ball1000. The count of
// P per impact is (forward N - forward 0) / N, that of P^-1 (backward N - forward N) / N.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/chatter.hpp"

namespace {

using namespace chatter;

template <real_number Real>
std::vector<impact_state<Real>> forward_orbit(const impact_map<Real>& map, impact_state<Real> x, long impacts) {
  std::vector<impact_state<Real>> orbit;
  orbit.reserve(static_cast<std::size_t>(impacts));
  if constexpr (is_enclosure_v<Real>) {
    for (long n = 0; n < impacts; ++n) orbit.push_back(x = map.forward(x).state);
  } else {
    const zeno_map<Real> plain{map, zeno_policy::underflow};
    for (long n = 0; n < impacts; ++n) orbit.push_back(x = plain(x).state);
  }
  return orbit;
}

template <real_number Real>
int run(const impact_map<Real>& map, const impact_state<Real>& start, bool backward, long impacts) {
  const std::vector<impact_state<Real>> orbit = forward_orbit(map, start, impacts);
  int events = 0;
  if (backward) {
    for (const impact_state<Real>& y : orbit) events += static_cast<int>(map.backward(y).what);
  }
  // Printed, so that no step is optimised away.
  std::printf("states=%zu events=%d\n", orbit.size(), events);
  return 0;
}

int usage() {
  std::fputs("usage: impact_counts double|long-double|quad|mpfr50|ball100|ball1000 forward|backward KAPPA N\n", stderr);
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
    const impact_map<Real> map{parameters<Real>(Real(kappa_value), Real(0.8))};
    return run<Real>(map, {Real(0), Real(1)}, backward, impacts);
  };
  auto on_balls = [&](unsigned digits) {
    const precision_scope<ball> scope(digits);
    const impact_map<ball> map{parameters<ball>(ball::from_decimal(kappa), ball::from_decimal("0.8"))};
    return run<ball>(map, resting_before_detachment<ball>(), backward, impacts);
  };
  if (type == "double") return floating.operator()<double>();
  if (type == "long-double") return floating.operator()<long double>();
  if (type == "quad") return floating.operator()<quad>();
  if (type == "mpfr50") return floating.operator()<mpfr50>();
  if (type == "ball100") return on_balls(100);
  if (type == "ball1000") return on_balls(1000);
  return usage();
}
