#include "curve_output.hpp"

#include "chatter/error.hpp"
#include "options.hpp"

namespace chatter::cli {

void add_curve_options(CLI::App& app, curve_options& o, const char* w_max_default) {
  o.w_max = w_max_default;
  add_text(app, "--w-max", o.w_max, "Top of the view: parts of curves above it are not refined or drawn")
      ->capture_default_str();
  add_text(app, "--step", o.step, "Longest segment between tracked points, as a fraction of the view")
      ->capture_default_str();
  add_text(app, "--w-min", o.w_min, "Bottom of the view (a zoom; steps are fractions of the view)")
      ->capture_default_str();
  add_text(app, "--phase-from", o.phase_from, "Left end of the figure's phase axis")->capture_default_str();
  add_text(app, "--phase-span", o.phase_span, "Width of the figure's phase axis, at most one period (a zoom)")
      ->capture_default_str();
}

curve_setup parse_curve_options(const curve_options& o) {
  curve_setup s{};
  const double w_max = parse_option<double>("--w-max", o.w_max);
  if (!(w_max > 0)) throw error("--w-max '" + o.w_max + "': must be > 0");
  const double step = parse_option<double>("--step", o.step);
  if (!(step >= 1e-6 && step <= 0.1)) throw error("--step '" + o.step + "': must lie in [1e-6, 0.1]");
  s.w_min = parse_option<double>("--w-min", o.w_min);
  if (!(s.w_min >= 0 && s.w_min < w_max)) throw error("--w-min '" + o.w_min + "': must lie in [0, --w-max)");
  s.phase_span = parse_option<double>("--phase-span", o.phase_span);
  if (!(s.phase_span > 0 && s.phase_span <= 1)) throw error("--phase-span '" + o.phase_span + "': must lie in (0, 1]");
  s.view.w_max = w_max;
  s.view.w_span = w_max - s.w_min;
  s.view.tau_span = s.phase_span;
  s.tracking.max_step = step;
  s.tracking.min_step = step / 100;
  s.phase_from = parse_option<double>("--phase-from", o.phase_from);
  if (!(std::abs(s.phase_from) <= 1)) throw error("--phase-from '" + o.phase_from + "': must lie in [-1, 1]");
  return s;
}

}  // namespace chatter::cli
