#pragma once
// The view and tracking of a curve (the invariant manifold, the discontinuity sets, ...) from the
// texts a user gives: the top and bottom of the view, the longest step and the phase window. The
// rules and their messages are the same for the CLI's options and the Python keywords.
#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "chatter/analysis/curve_tracker.hpp"
#include "chatter/analysis/invariant_manifold.hpp"
#include "chatter/io/argument_text.hpp"

namespace chatter {

struct curve_option_text {
  std::string w_max = "1.5";
  std::string w_min = "0";
  std::string step = "2e-3";
  std::string phase_from = "0";
  std::string phase_span = "1";
};

struct curve_setup {
  curve_view view;
  tracking_settings tracking;
  double phase_from = 0;  // the figure: phases [phase_from, phase_from + phase_span), w in [w_min, view.w_max]
  double phase_span = 1;
  double w_min = 0;
};

// Checked: w_max > 0, w_min in [0, w_max), step in [1e-6, 0.1], phase_span in (0, 1], phase_from
// in [-1, 1]; "NAME 'TEXT': RULE" otherwise, the names spelt in the given style.
curve_setup parse_curve_options(const curve_option_text& o, argument_style style);

// icr's error where the invariant manifold does not come back to w = 0 within `levels` levels:
// "NAME 'KAPPA': ...", with the front end's way to kappa_hat.
std::string no_chattering_region_text(argument_style style, std::string_view kappa_text, int levels);

// 2^e to two significant digits ("1.5e-151"), for exponents beyond any floating type's range.
std::string power_of_two_text(int e);

// The invariant manifold's seed distance d0 read at Real: in [2^min_seed_distance_exponent, 0.1],
// where the local manifold's points (w ~ d0^2) are normal numbers of the type.
template <real_number Real>
Real parse_seed_distance(const std::string& text, argument_style style, std::string_view precision_text) {
  const std::string name = argument_name(style, "seed-distance");
  const Real d = parse_option<Real>(name, text);
  const int e = min_seed_distance_exponent<Real>();
  using std::ldexp;
  if (!(d >= ldexp(Real(1), e) && d <= Real(1) / 10)) {
    throw error(fmt::format(
        "{} '{}': must lie in [2^{} (about {}), 0.1] at {} {}: the manifold's points have w ~ d^2, which must be a "
        "normal number",
        name, text, e, power_of_two_text(e), argument_name(style, "precision"), precision_text));
  }
  return d;
}

}  // namespace chatter
