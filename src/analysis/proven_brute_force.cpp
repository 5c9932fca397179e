#include "chatter/analysis/proven_brute_force.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace chatter {

namespace {

// The double diagram's initial condition: exact dyadic doubles, hence exact balls.
impact_state<ball> initial_condition(const proven_brute_force_settings& s, std::int64_t ic) {
  brute_force_settings<double> plain{};
  plain.seed = s.seed;
  plain.w0_max = s.w0_max;
  const impact_state<double> x = brute_force_initial_condition(plain, ic);
  return {ball(x.tau), ball(x.w)};
}

// Empty if each of the point's values is enclosed within the resolution, else which is not.
std::string too_wide(const diagram_point<ball>& p, const ball& resolution) {
  for (const auto& [value, name] : {std::pair{&p.flight_time, "flight time"}, {&p.phase, "phase"}, {&p.w, "w"}}) {
    if (!isfinite(*value) || radius(*value) > resolution) {
      return fmt::format("the {} has radius {} > the resolution {:g}", name, radius_text(*value),
                         static_cast<double>(resolution));
    }
  }
  return {};
}

// What the record keeps: the value rounded to 30 digits, its radius grown by the rounding (far
// below any resolution), so that a long record stays small in memory and on the wire.
ball kept(const ball& x) {
  const precision_scope<ball> scope(30);
  return x + ball(0);
}

}  // namespace

void check_proven_brute_force(const proven_brute_force_settings& s) {
  if (s.transient < 0 || s.record < 1 || s.initial_conditions < 1) {
    throw error("proven brute force: transient >= 0, record >= 1 and initial conditions >= 1");
  }
  if (s.zeno == zeno_policy::underflow) throw error("proven brute force: underflow is a floating-point artefact");
  if (!(s.resolution > 0)) throw error("proven brute force: the resolution must be > 0");
}

proven_trajectory proven_trajectory_at(const proven_brute_force_settings& s, std::int64_t k, std::int64_t ic,
                                       int digits) {
  using std::floor;
  const precision_scope<ball> scope(static_cast<unsigned>(digits));
  proven_trajectory out;
  out.digits = digits;
  const ball resolution(s.resolution);
  std::vector<diagram_point<ball>> points;
  try {
    const zeno_map<ball> z{
        impact_map<ball>{parameters<ball>(s.kappa[static_cast<std::size_t>(k)].enclose(), s.r.enclose())}, s.zeno};
    const orbit_end<ball> end = iterate_periodic<ball>(
        z, initial_condition(s, ic), s.transient + s.record, [&](std::int64_t n, const step_result<ball>& r) {
          out.impacts = n - 1;  // so that a decision thrown below still says how far the run got
          if (n > s.transient) {
            diagram_point<ball> p{kept(r.flight_time), kept(r.state.tau - floor(r.state.tau)), kept(r.state.w), r.what};
            out.reason = too_wide(p, resolution);
            if (!out.reason.empty()) return false;
            points.push_back(std::move(p));
          }
          out.impacts = n;
          return true;
        });
    if (end.last == event::undecided) {
      out.reason =
          std::string(end.reason ? end.reason : "undecided") + " (impact " + std::to_string(end.steps + 1) + ")";
      return out;
    }
    if (!out.reason.empty()) {
      out.reason += " (impact " + std::to_string(out.impacts + 1) + ")";
      return out;
    }
    // An early end (rest, or stuck under stall) repeats its state with flight time zero.
    if (static_cast<std::int64_t>(points.size()) < s.record) {
      diagram_point<ball> last{ball(0), kept(end.state.tau - floor(end.state.tau)), kept(end.state.w), end.last};
      out.reason = too_wide(last, resolution);
      if (!out.reason.empty()) {
        out.reason += " (impact " + std::to_string(end.steps) + ")";
        return out;
      }
      points.resize(static_cast<std::size_t>(s.record), last);
    }
  } catch (const undecided& e) {
    out.reason = std::string(e.reason()) + " (impact " + std::to_string(out.impacts + 1) + ")";
    return out;
  }
  out.points = std::move(points);
  out.proven = true;
  return out;
}

int estimated_trajectory_digits(const proven_brute_force_settings& s) {
  return ladder_digits_for(0.1, s.transient + s.record);
}

proven_trajectory proven_brute_force_trajectory(const proven_brute_force_settings& s, std::int64_t k, std::int64_t ic) {
  const int max_digits = s.ladder.max_digits;
  int digits =
      std::clamp(s.ladder.start_digits > 0 ? s.ladder.start_digits : estimated_trajectory_digits(s), 20, max_digits);
  proven_trajectory out;
  for (int runs = 1;; ++runs) {
    out = proven_trajectory_at(s, k, ic, digits);
    out.runs = runs;
    if (out.proven || digits >= max_digits) return out;
    digits = std::min(max_digits, next_rung_digits(digits, out.impacts, s.transient + s.record));
  }
}

bool double_agrees(const proven_trajectory& proven, std::span<const diagram_point<double>> plain, double tolerance) {
  if (!proven.proven || proven.points.size() != plain.size()) return false;
  for (std::size_t n = 0; n < plain.size(); ++n) {
    if (!(std::abs(static_cast<double>(proven.points[n].flight_time) - plain[n].flight_time) <= tolerance)) {
      return false;
    }
  }
  return true;
}

void dark_region_tally::add(const proven_trajectory& p, std::span<const diagram_point<double>> plain,
                            const window_rules& rules) {
  std::vector<double> flights;
  for (const diagram_point<double>& x : plain) flights.push_back(x.flight_time);
  const bool dark = classify_window<double>(flights, rules) == window_kind::scattered;
  const bool agrees = double_agrees(p, plain, rules.tolerance);
  ++trajectories;
  proven += p.proven;
  agreeing += agrees;
  if (dark) {
    ++double_dark;
    if (!p.proven) {
      ++double_dark_undecided;
    } else if (agrees) {
      ++double_dark_dynamics;
    } else {
      ++double_dark_rounding;
    }
  }
  if (p.proven) {
    flights.clear();
    for (const diagram_point<ball>& x : p.points) flights.push_back(static_cast<double>(x.flight_time));
    proven_dark += classify_window<double>(flights, rules) == window_kind::scattered;
  }
}

}  // namespace chatter
