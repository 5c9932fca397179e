#include "chatter/analysis/proven_return_number.hpp"

#include <algorithm>
#include <cmath>

#include "chatter/real_types.hpp"

namespace chatter {

ball decimal_parameter::enclose() const {
  const ball a = ball::from_decimal(first);
  if (count <= 1 || index == 0) return a;
  const ball b = ball::from_decimal(last);
  if (index == count - 1) return b;
  return a + (b - a) * ball(static_cast<long>(index)) / ball(static_cast<long>(count - 1));
}

double decimal_parameter::estimate() const {
  const precision_scope<ball> scope(20);
  return static_cast<double>(enclose());
}

std::vector<decimal_parameter> decimal_grid(const std::string& first, const std::string& last, std::int64_t count) {
  std::vector<decimal_parameter> out;
  out.reserve(static_cast<std::size_t>(count));
  for (std::int64_t i = 0; i < count; ++i) out.push_back({first, last, i, count});
  return out;
}

proven_return proven_return_number_at(const decimal_parameter& kappa, const decimal_parameter& r,
                                      std::int64_t max_return, int digits) {
  const precision_scope<ball> scope(static_cast<unsigned>(digits));
  proven_return out;
  out.digits = digits;
  try {
    const zeno_map<ball> exact{impact_map<ball>{parameters<ball>(kappa.enclose(), r.enclose())}, zeno_policy::resolve};
    const detachment_return<ball> d =
        follow_detachment_orbit(exact, max_return, [&](std::int64_t n, const impact_state<ball>&) {
          out.impacts = n;  // so that a decision thrown later still says how far the run got
          return true;
        });
    out.status = d.status;
    out.impacts = d.impacts;
    if (d.status == return_status::undecided) {
      out.reason =
          std::string(d.reason ? d.reason : "the orbit stopped") + " (impact " + std::to_string(d.impacts + 1) + ")";
      return out;
    }
    out.proven = true;
    out.R = d.R;
    out.tau_inf = d.tau_inf;
    out.period = d.period;
  } catch (const undecided& e) {
    out.status = return_status::undecided;
    out.proven = false;
    out.reason = e.reason();
  }
  return out;
}

namespace {

// Digits that a run needs besides those its impacts lose (the decisions' own margin).
constexpr int base_digits = 30;

}  // namespace

int ladder_digits_for(double loss_per_impact, std::int64_t impacts) {
  return base_digits + static_cast<int>(std::ceil(loss_per_impact * static_cast<double>(impacts)));
}

int estimated_start_digits(const decimal_parameter& kappa, const decimal_parameter& r, std::int64_t max_return) {
  const zeno_map<double> exact{impact_map<double>{parameters<double>(kappa.estimate(), r.estimate())},
                               zeno_policy::resolve};
  const detachment_return<double> d = follow_detachment_orbit(exact, max_return);
  if (d.status == return_status::returned) return ladder_digits_for(0.6, d.R);
  // No return in double: most likely none in truth either, and that run must go all the way.
  // Balls lose more digits per impact than the orbit's neighbours diverge (their radii add up
  // in absolute value, the wrapping effect): about 0.6 to 0.7 on the long transients at r = 0.8.
  return ladder_digits_for(0.75, max_return + 2);
}

int next_rung_digits(int digits, std::int64_t impacts, std::int64_t needed) {
  const int doubled = 2 * digits;
  if (impacts <= 0) return doubled;
  // The run lost its digits at a roughly constant rate.
  const double loss = static_cast<double>(digits - base_digits) / static_cast<double>(impacts);
  const int enough = ladder_digits_for(1.15 * loss, needed);
  // At least a quarter more: a run that went (nearly) all the way may have stopped at a
  // decision that needs a few more digits than its impacts lost.
  return std::min(doubled, std::max(enough, digits + digits / 4));
}

int next_rung_digits(const proven_return& failed, std::int64_t max_return) {
  // No run goes further than R_max impacts before its last chattering (which contracts and
  // costs no digits).
  return next_rung_digits(failed.digits, failed.impacts, max_return + 2);
}

proven_return proven_return_number(const decimal_parameter& kappa, const decimal_parameter& r, std::int64_t max_return,
                                   const precision_ladder& ladder) {
  int digits = ladder.start_digits > 0 ? ladder.start_digits : estimated_start_digits(kappa, r, max_return);
  digits = std::clamp(digits, 20, ladder.max_digits);
  proven_return out;
  for (int runs = 1;; ++runs) {
    out = proven_return_number_at(kappa, r, max_return, digits);
    out.runs = runs;
    if (out.proven || digits >= ladder.max_digits) return out;
    digits = std::min(ladder.max_digits, next_rung_digits(out, max_return));
  }
}

}  // namespace chatter
