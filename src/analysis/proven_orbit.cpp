#include "chatter/analysis/proven_orbit.hpp"

#include <algorithm>
#include <cmath>

namespace chatter {

namespace {

// Significant bits a value keeps (exact values, zero included, keep all).
long kept_bits(const ball& x) { return accuracy_bits(x); }

proven_orbit run_at(const proven_orbit_request& q, int digits) {
  const precision_scope<ball> scope(static_cast<unsigned>(digits));
  proven_orbit out;
  out.digits = digits;
  const long needed = static_cast<long>(std::ceil(q.correct_digits * 3.3219280948873623)) + 2;
  try {
    const impact_map<ball> map{parameters<ball>(q.kappa.enclose(), q.r.enclose())};
    const zeno_map<ball> forward(map, q.policy);
    auto step = [&](const impact_state<ball>& x) { return q.inverse ? map.backward(x) : forward(x); };
    bool accurate = true;
    out.end = iterate_periodic<ball>(
        step, {q.tau.enclose(), q.w.enclose()}, q.impacts, [&](std::int64_t, const step_result<ball>& s) {
          out.steps.push_back(s);
          accurate =
              kept_bits(s.state.tau) >= needed && kept_bits(s.state.w) >= needed && kept_bits(s.flight_time) >= needed;
          return accurate;
        });
    if (out.end.last == event::undecided) {
      out.reason = std::string(out.end.reason ? out.end.reason : "undecided") + " (impact " +
                   std::to_string(out.end.steps + 1) + ")";
    } else if (!accurate) {
      out.reason = "fewer than " + std::to_string(q.correct_digits) + " correct digits left (impact " +
                   std::to_string(out.end.steps) + ")";
    } else {
      out.proven = true;
    }
  } catch (const undecided& e) {
    out.reason = e.reason();
  }
  return out;
}

}  // namespace

proven_orbit compute_proven_orbit(const proven_orbit_request& q) {
  // A chaotic orbit loses up to about one digit per impact on balls.
  int digits =
      std::clamp(static_cast<int>(std::min<std::int64_t>(q.impacts, 100000)) + q.correct_digits + 10, 20, q.max_digits);
  for (;;) {
    proven_orbit out = run_at(q, digits);
    if (out.proven || digits >= q.max_digits) return out;
    digits = std::min(q.max_digits, 2 * digits);
  }
}

}  // namespace chatter
