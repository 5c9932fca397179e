#pragma once
// What the curve subcommands (manifold, discontinuity, icr) share: the tracking options,
// CSV rows of tracked curves and drawing them in the (tau mod 1, w) plane.
#include <cmath>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "chatter/analysis/curve_tracker.hpp"
#include "chatter/io/curve_text.hpp"
#include "chatter/io/real_text.hpp"
#include "chatter/plot/figure.hpp"

namespace chatter::cli {

// The options of curve_option_text (the library checks them: parse_curve_options).
void add_curve_options(CLI::App& app, curve_option_text& o, const char* w_max_default);

// Appends "prefix,branch,s,tau,phase,w" rows; prefix may be empty (then no leading comma).
template <real_number Real>
void append_curve_rows(std::string& text, const std::string& prefix, const tracked_curve<Real>& c) {
  for (std::size_t b = 0; b < c.branches.size(); ++b) {
    for (const curve_point<Real>& p : c.branches[b]) {
      using std::floor;
      text += fmt::format("{}{},{},{},{},{}\n", prefix, b, format_real(p.s), format_real(p.x.tau),
                          format_real(Real(p.x.tau - floor(p.x.tau))), format_real(p.x.w));
    }
  }
}

// The branches as one polyline in (phase, w) with phase in [phase_from, phase_from + 1):
// NaN between branches and where the phase wraps.
template <real_number Real>
void add_curve(plot::figure& f, const tracked_curve<Real>& c, plot::rgb color, double width, double phase_from,
               const std::string& legend = {}) {
  std::vector<double> x, y;
  for (const auto& branch : c.branches) {
    double previous = NAN;
    for (const curve_point<Real>& p : branch) {
      const double tau = static_cast<double>(p.x.tau) - phase_from;
      const double phase = tau - std::floor(tau) + phase_from;
      if (std::abs(phase - previous) > 0.5) {
        x.push_back(NAN);
        y.push_back(NAN);
      }
      x.push_back(phase);
      y.push_back(static_cast<double>(p.x.w));
      previous = phase;
    }
    x.push_back(NAN);
    y.push_back(NAN);
  }
  f.line(x, y, color, width, legend);
}

}  // namespace chatter::cli
