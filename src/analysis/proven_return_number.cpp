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
    const impact_map<ball> map{parameters<ball>(kappa.enclose(), r.enclose())};
    const detachment_return<ball> d = follow_detachment_orbit(map, max_return);
    out.status = d.status;
    out.impacts = d.impacts;
    if (d.status == return_status::undecided) {
      out.reason = std::string(d.reason ? d.reason : "the orbit stopped") + " (impact " + std::to_string(d.impacts + 1) + ")";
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

int estimated_start_digits(const decimal_parameter& kappa, const decimal_parameter& r, std::int64_t max_return) {
  const impact_map<double> map{parameters<double>(kappa.estimate(), r.estimate())};
  const detachment_return<double> d = follow_detachment_orbit(map, max_return);
  const double transient = d.status == return_status::returned ? static_cast<double>(d.R) : static_cast<double>(d.impacts);
  return 30 + static_cast<int>(std::ceil(0.6 * transient));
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
    digits = std::min(ladder.max_digits, 2 * digits);
  }
}

}  // namespace chatter
