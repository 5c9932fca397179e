#include "chatter/io/decimal_text.hpp"

#include "chatter/error.hpp"
#include "chatter/io/argument_text.hpp"
#include "chatter/io/grid_text.hpp"
#include "chatter/model/parameters.hpp"

namespace chatter {

linear_grid<double> parse_grid_form(std::string_view name, const std::string& text, std::int64_t max_points) {
  const std::string option(name);
  linear_grid<double> g{0, 0, 1};
  try {
    g = parse_grid<double>(text);  // the form, N and its rules
  } catch (const error& e) {
    throw error(option + ": " + e.what());
  }
  if (g.n > max_points) {
    throw error(option + " '" + text + "': at most " + std::to_string(max_points) + " grid points here");
  }
  return g;
}

std::vector<decimal_parameter> parse_decimal_values(std::string_view name, const std::string& text, bool grid_allowed,
                                                    bool (*valid)(const ball&), std::string_view rule) {
  const std::string option(name);
  std::vector<decimal_parameter> values;
  if (grid_allowed && text.find(':') != std::string::npos) {
    const linear_grid<double> g = parse_grid_form(name, text, max_decimal_grid);
    const auto c1 = text.find(':');
    const auto c2 = text.find(':', c1 + 1);
    values = decimal_grid(text.substr(0, c1), text.substr(c1 + 1, c2 - c1 - 1), g.n);
  } else {
    parse_option<double>(name, text);  // the decimal syntax
    values = {{text, text, 0, 1}};
  }
  // Decimals of n digits are told apart from each other and from the bounds of the rules with about 3.4 n bits.
  const precision_scope<ball> scope(static_cast<unsigned>(text.size() + 20));
  const ball first = ball::from_decimal(values.front().first);
  const ball last = ball::from_decimal(values.front().last);
  if (!valid(first) || !valid(last)) throw error(option + " '" + text + "': " + std::string(rule));
  if (values.size() > 1 && !(first < last)) throw error(option + " '" + text + "': the range must run upwards, A < B");
  return values;
}

decimal_parameter parse_decimal_value(std::string_view name, const std::string& text, bool (*valid)(const ball&),
                                      std::string_view rule) {
  return parse_decimal_values(name, text, false, valid, rule).front();
}

bool valid_kappa_enclosure(const ball& kappa) { return parameters<ball>::valid_kappa(kappa); }
bool valid_r_enclosure(const ball& r) { return parameters<ball>::valid_r(r); }
bool lifts_off_enclosure(const ball& kappa) { return kappa > ball(1); }
bool valid_velocity_enclosure(const ball& w) { return !(w < ball(0)); }
bool any_enclosure(const ball& /*x*/) { return true; }

std::string ladder_limit_rule(std::string_view precision_name) {
  return "the ladder's limit needs " + std::string(precision_name) + " auto";
}

void check_proven_orbit(std::string_view impacts_name, std::int64_t impacts, std::string_view zeno_name,
                        zeno_policy policy, std::string_view precision_name) {
  const std::string precision(precision_name);
  if (policy == zeno_policy::underflow) {
    throw error(std::string(zeno_name) + " underflow: a floating-point artefact, not available with " + precision +
                " auto");
  }
  if (impacts > max_proven_orbit_impacts) {
    throw error(std::string(impacts_name) + " " + std::to_string(impacts) + ": at most " +
                std::to_string(max_proven_orbit_impacts) + " impacts with " + precision + " auto");
  }
}

void check_proven_threshold_digits(std::string_view digits_name, int digits, std::string_view max_digits_name,
                                   int max_digits) {
  if (digits + 20 > max_digits) {
    throw error(std::string(digits_name) + " " + std::to_string(digits) + ": needs at least " +
                std::to_string(digits + 20) + " working digits, more than " + std::string(max_digits_name) + " " +
                std::to_string(max_digits));
  }
}

std::string proven_value_text(const ball& x) { return midpoint_text(x, proven_shown_digits); }

std::string decimal_parameter_text(const decimal_parameter& x) {
  if (x.count == 1) return x.first;
  const precision_scope<ball> scope(30);
  return midpoint_text(x.enclose(), 17);
}

std::string bracket_end_text(const ball& end, int digits) { return midpoint_text(end, digits + 6); }

}  // namespace chatter
