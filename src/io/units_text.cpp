#include "chatter/io/units_text.hpp"

#include <cmath>

#include "chatter/error.hpp"

namespace chatter {
namespace {

double positive(argument_style style, const char* words, const std::string& text) {
  return parse_checked<double>(argument_name(style, words), text, is_positive, positive_rule);
}

}  // namespace

si_scales parse_si_scales(const unit_text& u, argument_style style) {
  const std::string g = argument_name(style, "g"), omega = argument_name(style, "omega");
  if (u.g.empty() != u.omega.empty()) throw error(g + " and " + omega + " go together: give both or neither");
  si_scales s;
  if (u.g.empty()) return s;
  const double gravity = positive(style, "g", u.g);
  const double frequency = positive(style, "omega", u.omega);
  s.dimensional = true;
  s.time = 2 * M_PI / frequency;
  s.length = 2 * M_PI * M_PI * gravity / (frequency * frequency);
  s.velocity = M_PI * gravity / frequency;
  return s;
}

std::string kappa_text(const unit_text& u, argument_style style) {
  const std::string kappa = argument_name(style, "kappa"), amplitude = argument_name(style, "amplitude");
  const std::string g = argument_name(style, "g"), omega = argument_name(style, "omega");
  if (u.amplitude.empty()) {
    if (u.kappa.empty()) throw error(kappa + " is required (or " + amplitude + " with " + g + " and " + omega + ")");
    return u.kappa;
  }
  if (!u.kappa.empty()) throw error(kappa + " and " + amplitude + " exclude each other: kappa = A Omega^2 / g");
  if (u.g.empty() || u.omega.empty()) throw error(amplitude + " needs " + g + " and " + omega);
  const double a = parse_checked<double>(
      amplitude, u.amplitude, [](double x) { return x >= 0; }, "must be >= 0");
  const double frequency = positive(style, "omega", u.omega);
  return format_real(a * frequency * frequency / positive(style, "g", u.g));
}

}  // namespace chatter
