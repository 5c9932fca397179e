#pragma once
// The command line's options, declared and read in one place: each add_* gives an option its
// name, help and rule; each parse_* reads a value at the chosen precision with an error that
// names the option, the value and the rule. Every subcommand goes through these, so the same
// malformed value gets the same answer everywhere.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "chatter/chatter.hpp"
#include "chatter/io/argument_text.hpp"
#include "chatter/io/decimal_text.hpp"
#include "chatter/io/grid_text.hpp"
#include "chatter/io/precision_text.hpp"
#include "chatter/sweep/parallel.hpp"

namespace chatter::cli {

// ---------------------------------------------------------------- sizes

// Work a single run may be asked for, checked before it starts (and stated in --help).
inline constexpr std::int64_t max_grid_points = 1000000000;  // points of A:B:N
inline constexpr double max_impacts_total = 1e11;            // impacts of a sweep, about an hour
inline constexpr double max_proven_impacts = 1e8;            // on balls an impact costs 40 us to 2 ms
// A proven diagram's trajectories share out evenly: at most a day of work for each worker (a thread
// of a process of the team).
inline constexpr double max_proven_impacts_per_worker = 5e7;

// ---------------------------------------------------------------- declaring options

// A whole number from lo to hi, written as decimal digits with an optional '-' (no '+', spaces,
// 0x or leading zeros: the same strictness as the real options).
CLI::Option* add_count(CLI::App& app, const std::string& name, std::int64_t& value, std::int64_t lo, std::int64_t hi,
                       const std::string& help);
CLI::Option* add_count(CLI::App& app, const std::string& name, int& value, int lo, int hi, const std::string& help);

// A value kept as text (parsed later at the run's precision): never empty.
CLI::Option* add_text(CLI::App& app, const std::string& name, std::string& value, const std::string& help);

// Input files named on the command line (positional when name has no dash): none empty.
CLI::Option* add_inputs(CLI::App& app, const std::string& name, std::vector<std::string>& value,
                        const std::string& help);

// A comma-separated list 'A[,B...]' split into its parts, none empty (the error names the option
// unless it is empty, as in a validator, whose message CLI11 prefixes with the option).
std::vector<std::string> list_parts(std::string_view option, const std::string& text);

// One of the names (the first line of --help lists them).
CLI::Option* add_choice(CLI::App& app, const std::string& name, std::string& value,
                        const std::vector<std::string>& names, const std::string& help);

// The model: --kappa (help says what the subcommand needs of it) and --r (0 < r < 1).
CLI::Option* add_kappa(CLI::App& app, std::string& value, const std::string& help);
CLI::Option* add_r(CLI::App& app, std::string& value, const std::string& help = "Restitution coefficient, 0 < r < 1");

// --threads, 0 (all cores) to 1024; what: the part of the run that is parallel.
inline constexpr int max_threads = 1024;
CLI::Option* add_threads(CLI::App& app, int& value, const std::string& what = "");

// --part K/M: the K-th of M consecutive blocks of a sweep's items, items [(K-1) n / M, K n / M),
// for a sweep run in pieces (a batch array's tasks, or one after another): the pieces' rows,
// joined in order under one header, are the whole sweep's output.
struct sweep_part {
  std::int64_t k = 1;
  std::int64_t m = 1;
  std::int64_t first(std::int64_t n) const { return (k - 1) * n / m; }
  std::int64_t end(std::int64_t n) const { return k * n / m; }
  bool whole() const { return m == 1; }
};
CLI::Option* add_part(CLI::App& app, std::string& value, const std::string& items);
// The part named by the option's text (empty: the whole sweep) of a sweep of n `items`.
sweep_part parse_part(const std::string& text, std::int64_t n, const std::string& items);
// --plot draws a whole sweep: with a part, an error.
void reject_plot_of_part(const std::string& plot, const sweep_part& part);
template <class T>
std::vector<T> part_of(const std::vector<T>& all, const sweep_part& p) {
  const auto n = static_cast<std::int64_t>(all.size());
  return std::vector<T>(all.begin() + p.first(n), all.begin() + p.end(n));
}

// --zeno resolve | stall | underflow; help says where it applies.
CLI::Option* add_zeno(CLI::App& app, std::string& value, const std::string& help);
zeno_policy zeno_policy_named(std::string_view name);
// --zeno P[,P...], each by the rule of add_zeno.
CLI::Option* add_zeno_list(CLI::App& app, std::string& value, const std::string& help);

// --out style files (never empty) and --plot, whose name must end in .png or .svg.
CLI::Option* add_output(CLI::App& app, const std::string& name, std::string& value, const std::string& help);
CLI::Option* add_figure(CLI::App& app, std::string& value, const std::string& help);
std::string figure_rule(const std::string& path);  // empty if the name is a figure's

// --max-digits of the ladder of --precision auto (`when`: where the ladder is climbed).
CLI::Option* add_max_digits(CLI::App& app, int& value, const std::string& when = "With --precision auto");

// An option the chosen mode does not use is an error that says why, never ignored in silence.
void reject_if_given(const CLI::App& app, const std::string& option, bool unused, const std::string& why);

// ---------------------------------------------------------------- precisions

// The names of the real types, parse_precision and with_precision: io/precision_text.hpp.
CLI::Option* add_precision(CLI::App& app, std::string& value, precision_forms forms = {});

// ---------------------------------------------------------------- reading values

// parse_whole, parse_option, parse_checked, parse_velocity: io/argument_text.hpp.

template <real_number Real>
Real parse_kappa(const std::string& text) {
  return parse_checked<Real>("--kappa", text, parameters<Real>::valid_kappa, parameters<Real>::kappa_rule);
}

template <real_number Real>
Real parse_r(const std::string& text) {
  return parse_checked<Real>("--r", text, parameters<Real>::valid_r, parameters<Real>::r_rule);
}

template <real_number Real>
parameters<Real> parse_parameters(const std::string& kappa_text, const std::string& r_text) {
  return parameters<Real>(parse_kappa<Real>(kappa_text), parse_r<Real>(r_text));
}

// One value, or with a ':' a grid A:B:N (N at most max_points), both ends checked by `valid`.
template <real_number Real, class Rule>
linear_grid<Real> parse_value_or_grid(std::string_view option, const std::string& text, Rule&& valid,
                                      std::string_view rule, std::int64_t max_points);

// For --precision auto: the same forms as decimal texts, parse_decimal_values and its rules:
// io/decimal_text.hpp.

// A sweep over the points of --r TEXT (`points` of them) failing at one, as the error of --r:
// "--r 'TEXT': why" for one value, "--r 'TEXT' at r = X: why" in a grid (X = r_at(index)).
std::string r_point_error(const std::string& text, std::int64_t points, double r, const std::string& why);
template <class RAt, class Sweep>
auto naming_r(const std::string& text, std::int64_t points, RAt&& r_at, Sweep&& sweep) {
  try {
    return sweep();
  } catch (const item_error& e) {
    throw error(r_point_error(text, points, r_at(e.index()), e.what()));
  }
}

// ---------------------------------------------------------------- implementation of the templates

template <real_number Real, class Rule>
linear_grid<Real> parse_value_or_grid(std::string_view option, const std::string& text, Rule&& valid,
                                      std::string_view rule, std::int64_t max_points) {
  const std::string name(option);
  if (text.find(':') == std::string::npos) {
    const Real x = parse_checked<Real>(option, text, valid, rule);
    return {x, x, 1};
  }
  parse_grid_form(option, text, max_points);
  linear_grid<Real> g{Real(0), Real(0), 1};
  try {
    g = parse_grid<Real>(text);
  } catch (const error& e) {
    throw error(name + ": " + e.what());
  }
  if (!valid(g.first) || !valid(g.last)) throw error(name + " '" + text + "': " + std::string(rule));
  return g;
}

}  // namespace chatter::cli
