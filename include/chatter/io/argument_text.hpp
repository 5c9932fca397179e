#pragma once
// Values a user gives by name (a command-line option, a keyword argument of the Python module),
// read at the run's precision. Every error names the argument, the value as given and the rule,
// "NAME 'TEXT': RULE", so that the same bad value gets the same answer from every front end.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "chatter/accumulation.hpp"
#include "chatter/error.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/real.hpp"

namespace chatter {

// How a front end spells an argument's name: the CLI's option "--w-max" or the Python keyword
// "w_max", from the words "w-max".
enum class argument_style { option, keyword };
std::string argument_name(argument_style style, std::string_view words);

// The rule of every whole-number argument given as text: digits, an optional '-', no leading
// zeros, from lo to hi. Empty if the text obeys it, else the reason ("'x' is not a whole number
// from LO to HI").
std::string whole_number_error(const std::string& text, std::int64_t lo, std::int64_t hi);

// A whole number given as text, "NAME: 'x' is not a whole number from LO to HI" otherwise.
std::int64_t parse_whole(std::string_view name, const std::string& text, std::int64_t lo, std::int64_t hi);

// A whole number given as a number, by the same rule.
std::int64_t check_whole(std::string_view name, std::int64_t value, std::int64_t lo, std::int64_t hi);

// One of the names, "NAME: 'x' is not one of A, B, C" otherwise; returns its index.
std::size_t parse_choice(std::string_view name, std::string_view text, std::initializer_list<std::string_view> names);

// The accumulation policies by name, in the order of zeno_policy; "NAME: 'x' is not one of ..."
// for any other.
inline constexpr std::string_view zeno_policy_names[] = {"resolve", "stall", "underflow"};
zeno_policy parse_zeno_policy(std::string_view name, std::string_view text);

// parse_real with the argument's name in the message: "NAME: 'x' is not ...".
template <real_number Real>
Real parse_option(std::string_view name, std::string_view text) {
  try {
    return parse_real<Real>(text);
  } catch (const error& e) {
    throw error(std::string(name) + ": " + e.what());
  }
}

// x (given as `text`) if it satisfies the rule, "NAME 'TEXT': RULE" otherwise.
template <real_number Real, class Rule>
Real check_argument(std::string_view name, std::string_view text, Real x, Rule&& valid, std::string_view rule) {
  if (!valid(x)) throw error(std::string(name) + " '" + std::string(text) + "': " + std::string(rule));
  return x;
}

// A value read from text that must satisfy a rule.
template <real_number Real, class Rule>
Real parse_checked(std::string_view name, const std::string& text, Rule&& valid, std::string_view rule) {
  return check_argument<Real>(name, text, parse_option<Real>(name, text), valid, rule);
}

// A length, a time, a frequency: > 0.
inline constexpr std::string_view positive_rule = "must be > 0";
inline bool is_positive(double x) { return x > 0; }

// A velocity: finite and >= 0 as typed (is_negative_decimal: "-0" is negative too).
inline constexpr std::string_view velocity_rule = "w must be >= 0";
template <real_number Real>
Real parse_velocity(std::string_view name, const std::string& text) {
  return parse_checked<Real>(
      name, text, [&](const Real& w) { return !(w < Real(0)) && !is_negative_decimal(text); }, velocity_rule);
}

}  // namespace chatter
