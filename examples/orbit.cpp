// The library in a few lines: build the map for (kappa, r), step forward,
// hand an orbit to an observer, and step back.
#include <cmath>
#include <cstdio>

#include <chatter/chatter.hpp>

int main() {
  using namespace chatter;
  const impact_map<double> map(parameters<double>(1.8, 0.8));  // kappa, r

  // One step of P from (tau, w) = (0, 1).
  const step_result<double> s = map.forward({0.0, 1.0});
  std::printf("P(0, 1) = (%.17g, %.17g), %s after %.6f periods\n", s.state.tau, s.state.w,
              std::string(to_string(s.what)).c_str(), s.flight_time);

  // Ten impacts through an observer.
  iterate<double>(forward_map<double>{map}, {0.0, 1.0}, 10, [](std::int64_t n, const step_result<double>& r) {
    std::printf("%2lld  tau = %10.6f  w = %.6f  %s\n", static_cast<long long>(n), r.state.tau, r.state.w,
                std::string(to_string(r.what)).c_str());
  });

  // P^-1 undoes P, to rounding.
  const impact_state<double> back = map.backward(s.state).state;
  const double error = std::abs(back.tau) + std::abs(back.w - 1.0);
  if (error > 1e-12) return 1;
  std::printf("P^-1 returns to tau = 0, w = 1 (error %.1e)\n", error);
  return 0;
}
