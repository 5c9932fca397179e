#pragma once
// What every subcommand shares: reading option values at the chosen precision
// with errors that name the option, the value and the rule; choosing the real
// type at run time; reading standard input whole.
#include <CLI/CLI.hpp>

#include <string>
#include <string_view>
#include <vector>

#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/chatter.hpp"
#include "chatter/io/state_text.hpp"
#include "chatter/sweep/grid.hpp"

namespace chatter::cli {

// The --precision values, in the order --help lists them.
inline const std::vector<std::string> precision_names = {"double", "long-double", "quad", "mpfr50"};

// with_auto: also 'auto', proven on balls (the subcommand handles it before with_precision).
void add_precision_option(CLI::App& app, std::string& precision, bool with_auto = false);

// Calls f.template operator()<Real>() with the real type named by `name`.
template <class F>
decltype(auto) with_precision(std::string_view name, F&& f) {
  if (name == "double") return f.template operator()<double>();
  if (name == "long-double") return f.template operator()<long double>();
  if (name == "quad") return f.template operator()<quad>();
  if (name == "mpfr50") return f.template operator()<mpfr50>();
  throw error("--precision '" + std::string(name) + "' is not one of double, long-double, quad, mpfr50");
}

// The --zeno values (CLI11 has checked the spelling).
inline zeno_policy zeno_policy_named(std::string_view name) {
  if (name == "stall") return zeno_policy::stall;
  if (name == "underflow") return zeno_policy::underflow;
  return zeno_policy::resolve;
}

// parse_real with the option's name in the message: "--kappa: 'x' is not ...".
template <real_number Real>
Real parse_option(std::string_view option, std::string_view text) {
  try {
    return parse_real<Real>(text);
  } catch (const error& e) {
    throw error(std::string(option) + ": " + e.what());
  }
}

// A grid A:B:N for --kappa, with the option in the message.
template <real_number Real>
linear_grid<Real> parse_option_grid(std::string_view text) {
  try {
    return parse_grid<Real>(text);
  } catch (const error& e) {
    throw error(std::string("--kappa: ") + e.what());
  }
}

// kappa and r from their option texts, each checked against its rule.
template <real_number Real>
Real parse_kappa(const std::string& text) {
  const Real kappa = parse_option<Real>("--kappa", text);
  if (!parameters<Real>::valid_kappa(kappa)) throw error("--kappa '" + text + "': " + parameters<Real>::kappa_rule);
  return kappa;
}

template <real_number Real>
Real parse_r(const std::string& text) {
  const Real r = parse_option<Real>("--r", text);
  if (!parameters<Real>::valid_r(r)) throw error("--r '" + text + "': " + parameters<Real>::r_rule);
  return r;
}

template <real_number Real>
parameters<Real> parse_parameters(const std::string& kappa_text, const std::string& r_text) {
  return parameters<Real>(parse_kappa<Real>(kappa_text), parse_r<Real>(r_text));
}

// A velocity: finite and >= 0.
template <real_number Real>
Real parse_velocity(std::string_view option, std::string_view text) {
  const Real w = parse_option<Real>(option, text);
  if (w < Real(0)) throw error(std::string(option) + " '" + std::string(text) + "': w must be >= 0");
  return w;
}

// For --precision auto: the decimal texts of an option that takes one value (or, with
// grid_allowed, a grid A:B:N), the form checked as parse_grid does and both ends on enclosures
// wide enough to tell the decimals apart, by `valid` (named by `rule` in the error).
inline constexpr std::int64_t max_decimal_grid = 1000000;
std::vector<decimal_parameter> parse_decimal_values(std::string_view option, const std::string& text, bool grid_allowed,
                                                    bool (*valid)(const ball&), const char* rule);
bool valid_r_enclosure(const ball& r);    // 0 < r < 1
bool lifts_off_enclosure(const ball& kappa);  // kappa > 1

}  // namespace chatter::cli
