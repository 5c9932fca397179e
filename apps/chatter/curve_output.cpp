#include "curve_output.hpp"

#include "options.hpp"

namespace chatter::cli {

void add_curve_options(CLI::App& app, curve_option_text& o, const char* w_max_default) {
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

}  // namespace chatter::cli
