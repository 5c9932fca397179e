#include "manifold_command.hpp"

#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "chatter/analysis/invariant_manifold.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {
void setup_manifold(CLI::App& app, manifold_options& o) {
  add_kappa(app, o.kappa, "Peak table acceleration in units of g, > 1")->required();
  add_r(app, o.r)->required();
  add_count(app, "--levels", o.levels, 1, 400,
            "Backward iterates of the fundamental domain on the invariant parabola (1 to 400); the curve grows by "
            "1 / (1 - Theta_inf) per level, 1.14 at r = 0.8 but 1.03 at r = 0.95")
      ->capture_default_str();
  add_text(app, "--seed-distance", o.seed_distance, "Distance tau_D - tau where the fundamental domain starts")
      ->capture_default_str();
  add_curve_options(app, o.curve, "1.5");
  add_precision(app, o.precision);
  add_figure(app, o.plot, "Draw the manifold in the (tau mod 1, w) plane (PNG or SVG)");
  app.footer(
      "Writes 'branch,sigma,level,tau,phase,w': the tracked points in order along the curve, split into branches\n"
      "where P^-k is discontinuous (a backward flight grazes) or the curve leaves the view. sigma < 0: the invariant\n"
      "parabola itself near (tau_D, 0); sigma = k + u: P^-k of the parabola point at distance d0 (1 - Theta_inf)^-u.\n"
      "tau is absolute (the manifold runs back through earlier periods), phase = tau mod 1. A summary goes to stderr.");
}

void run_manifold(const manifold_options& o, std::ostream& out) {
  with_precision(parse_precision("--precision", o.precision, {}), [&]<class Real>() {
    const parameters<Real> p = parse_parameters<Real>(o.kappa, o.r);
    if (!(p.kappa() > Real(1))) throw error("--kappa '" + o.kappa + "': the manifold from (tau_D, 0) needs kappa > 1");
    const curve_setup setup = parse_curve_options(o.curve, argument_style::option);
    manifold_settings<Real> s;
    s.levels = o.levels;
    s.seed_distance = parse_seed_distance<Real>(o.seed_distance, argument_style::option, o.precision);
    s.view = setup.view;
    s.tracking = setup.tracking;
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    const impact_map<Real> map(p);
    progress_bar bar("manifold");
    s.tracking.progress = [&](double fraction) { bar.update_fraction(fraction); };
    const tracked_curve<Real> c = invariant_manifold(map, s);
    bar.finish();
    std::string text = "branch,sigma,level,tau,phase,w\n";
    for (std::size_t b = 0; b < c.branches.size(); ++b) {
      for (const curve_point<Real>& q : c.branches[b]) {
        using std::floor;
        text += fmt::format("{},{},{},{},{},{}\n", b, format_real(q.s), manifold_parameterisation<Real>::level(q.s),
                            format_real(q.x.tau), format_real(Real(q.x.tau - floor(q.x.tau))), format_real(q.x.w));
      }
    }
    if (figure_file) {
      plot::figure f(fmt::format("invariant manifold from (\u03c4D, 0), \u03ba = {}, r = {}: {} backward iterates",
                                 o.kappa, o.r, o.levels),
                     {setup.phase_from, setup.phase_from + setup.phase_span, "\u03c4 mod 1"},
                     {setup.w_min, setup.view.w_max, "w"});
      add_curve(f, c, {0.05, 0.05, 0.05}, 1.0, setup.phase_from, "manifold");
      const double tau_d = static_cast<double>(map.phases().tau_d);
      f.points({tau_d - std::floor(tau_d - setup.phase_from)}, {0.0}, {0.85, 0.1, 0.1}, 5.0, "(\u03c4D, 0)");
      save_figure(f, *figure_file);
    }
    std::cerr << fmt::format("manifold: {} branches, {} points, {} discontinuities, {} evaluations{}\n",
                             c.branches.size(), c.points(), c.jumps, c.evaluations,
                             c.truncated ? ", truncated at the budget of points or evaluations" : "");
    out << text;
  });
}

}  // namespace chatter::cli
