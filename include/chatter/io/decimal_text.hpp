#pragma once
// The arguments of the proven runs (the CLI's --precision auto, the Python module's
// precision='auto') and the texts of their results: each parameter is the decimal as the user
// wrote it, enclosed at every working precision from its own digits (never through double). The
// rules of these runs live here once; every message names the argument as its front end calls it
// ("--kappa" on the command line, "kappa" in Python): "NAME 'TEXT': RULE".
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "chatter/accumulation.hpp"
#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/ball.hpp"
#include "chatter/sweep/grid.hpp"

namespace chatter {

// ---------------------------------------------------------------- decimal parameters

// The form A:B:N and N's rules, at double (the ends are read again by the caller), with at most
// max_points points: "NAME: ..." or "NAME 'TEXT': at most M grid points here".
linear_grid<double> parse_grid_form(std::string_view name, const std::string& text, std::int64_t max_points);

// One decimal A or, where grid_allowed, a grid A:B:N of them (N at most max_decimal_grid), both
// ends on enclosures wide enough to tell the decimals apart and checked by `valid`.
inline constexpr std::int64_t max_decimal_grid = 1000000;
std::vector<decimal_parameter> parse_decimal_values(std::string_view name, const std::string& text, bool grid_allowed,
                                                    bool (*valid)(const ball&), std::string_view rule);
decimal_parameter parse_decimal_value(std::string_view name, const std::string& text, bool (*valid)(const ball&),
                                      std::string_view rule);

// The rules on enclosures (their texts: parameters<Real>::kappa_rule, r_rule, velocity_rule,
// lift_off_rule).
bool valid_kappa_enclosure(const ball& kappa);  // kappa >= 0
bool valid_r_enclosure(const ball& r);          // 0 < r < 1
bool lifts_off_enclosure(const ball& kappa);    // kappa > 1
bool valid_velocity_enclosure(const ball& w);   // w >= 0
bool any_enclosure(const ball& x);              // a phase: every value
inline constexpr std::string_view lift_off_rule =
    "every kappa must be > 1 (the return number needs a detachment phase)";

// ---------------------------------------------------------------- the ladder and the runs

// The ladder's last rung (precision_ladder::max_digits), from min_ladder_digits to
// max_ladder_digits; asked for without auto it is an error with this reason.
inline constexpr int default_ladder_digits = precision_ladder{}.max_digits;
inline constexpr int min_ladder_digits = 20;
inline constexpr int max_ladder_digits = 100000;
std::string ladder_limit_rule(std::string_view precision_name);  // "the ladder's limit needs PRECISION auto"

// The proven orbit: at most max_proven_orbit_impacts steps, and no underflow policy (a
// floating-point artefact).
inline constexpr std::int64_t max_proven_orbit_impacts = 100000;
void check_proven_orbit(std::string_view impacts_name, std::int64_t impacts, std::string_view zeno_name,
                        zeno_policy policy, std::string_view precision_name);

// kappa_hat on balls: to `digits` significant digits (30 where not asked), which needs
// digits + 20 working digits within the ladder's last rung.
inline constexpr int default_proven_threshold_digits = 30;
void check_proven_threshold_digits(std::string_view digits_name, int digits, std::string_view max_digits_name,
                                   int max_digits);

// ---------------------------------------------------------------- results as text

// A value of a proven result: Arb writes only the digits the radius leaves correct (to one unit
// in the last), at most proven_shown_digits; its radius: radius_text.
inline constexpr int proven_shown_digits = 25;
std::string proven_value_text(const ball& x);

// A parameter of a proven run as a CSV shows it: the decimal as typed, or a grid point's
// midpoint at 30 digits to 17 significant digits.
std::string decimal_parameter_text(const decimal_parameter& x);

// An end of kappa_hat's proven bracket, an exact point: digits + 6 significant digits, enough to
// show where the two ends part and one more.
std::string bracket_end_text(const ball& end, int digits);

}  // namespace chatter
