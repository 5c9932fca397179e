#include "chatter/io/curve_text.hpp"

#include <cmath>

#include "chatter/error.hpp"

namespace chatter {

curve_setup parse_curve_options(const curve_option_text& o, argument_style style) {
  const std::string w_max_name = argument_name(style, "w-max");
  auto read = [&](const char* words, const std::string& text, auto&& valid, const std::string& rule) {
    const std::string name = argument_name(style, words);
    return parse_checked<double>(name, text, valid, rule);
  };
  curve_setup s{};
  const double w_max = read("w-max", o.w_max, is_positive, std::string(positive_rule));
  const double step = read(
      "step", o.step, [](double x) { return x >= 1e-6 && x <= 0.1; }, "must lie in [1e-6, 0.1]");
  s.w_min = read(
      "w-min", o.w_min, [&](double x) { return x >= 0 && x < w_max; }, "must lie in [0, " + w_max_name + ")");
  s.phase_span = read(
      "phase-span", o.phase_span, [](double x) { return x > 0 && x <= 1; }, "must lie in (0, 1]");
  s.view.w_max = w_max;
  s.view.w_span = w_max - s.w_min;
  s.view.tau_span = s.phase_span;
  s.tracking.max_step = step;
  s.tracking.min_step = step / 100;
  s.phase_from = read(
      "phase-from", o.phase_from, [](double x) { return std::abs(x) <= 1; }, "must lie in [-1, 1]");
  return s;
}

std::string no_chattering_region_text(argument_style style, std::string_view kappa_text, int levels) {
  return fmt::format(
      "{} '{}': the invariant manifold from (tau_D, 0) does not come back to w = 0 within {} levels, so there is no "
      "invariant chattering region (it exists for kappa >= kappa_hat; {} gives kappa_hat)",
      argument_name(style, "kappa"), kappa_text, levels,
      style == argument_style::option ? "chatter threshold" : "chatter.kappa_hat");
}

std::string power_of_two_text(int e) {
  const double decimal = e * std::log10(2.0);
  const double exponent = std::floor(decimal);
  return fmt::format("{:.1f}e{}", std::pow(10.0, decimal - exponent), static_cast<long long>(exponent));
}

}  // namespace chatter
