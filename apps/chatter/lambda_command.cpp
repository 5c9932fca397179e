#include "lambda_command.hpp"

#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "chatter/analysis/lambda_map.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {

void setup_lambda(CLI::App& app, lambda_options& o) {
  add_r(app, o.r)->required();
  CLI::Option* kappa = add_kappa(app, o.kappa, "Also give the invariant parabola at this kappa (> 1)");
  add_count(app, "--table", o.table, 1, 1000000, "Write f(lambda) at N points of (0, 2/3) instead (1 to 1e6)")
      ->excludes(kappa);
  add_figure(app, o.plot, "Draw f(lambda) against the diagonal (PNG or SVG)");
  app.footer(
      "Writes 'r,lambda_inf,theta_inf' (with --kappa also 'kappa,tau_d,coefficient': the invariant parabola is\n"
      "w = coefficient * lambda_inf * (tau_d - tau)^2), or with --table N the rows 'lambda,f,theta'.\n"
      "f(lambda) = -r (1 - (1 - lambda) / (1 - Theta)^2), Theta = 3/2 - sqrt(9/4 - 3 lambda) (paper, eqs. 24, 25).");
}

void run_lambda(const lambda_options& o, std::ostream& out) {
  const double r = parse_r<double>(o.r);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  const double inf = lambda_fixed_point(r);
  std::string text;
  if (o.table > 0) {
    text = "lambda,f,theta\n";
    progress_bar bar("lambda --table");
    for (int i = 1; i <= o.table; ++i) {
      if (i % 8192 == 0) bar.update(i, o.table);
      const double l = (2.0 / 3) * i / (o.table + 1);
      text += fmt::format("{},{},{}\n", format_real(l), format_real(lambda_map(l, r)), format_real(lambda_theta(l)));
    }
  } else if (o.kappa.empty()) {
    text = fmt::format("r,lambda_inf,theta_inf\n{},{},{}\n", format_real(r), format_real(inf),
                       format_real(lambda_theta(inf)));
  } else {
    const double kappa = parse_kappa<double>(o.kappa);
    if (!(kappa > 1)) throw error("--kappa '" + o.kappa + "': the invariant parabola needs kappa > 1");
    const impact_map<double> map(parameters<double>(kappa, r));
    text = fmt::format("r,lambda_inf,theta_inf,kappa,tau_d,coefficient\n{},{},{},{},{},{}\n", format_real(r),
                       format_real(inf), format_real(lambda_theta(inf)), format_real(kappa),
                       format_real(map.phases().tau_d), format_real(parabola_coefficient(map)));
  }
  if (figure_file) {
    std::vector<double> l, f;
    for (int i = 1; i < 400; ++i) {
      const double x = 0.62 * i / 400;
      l.push_back(x);
      f.push_back(lambda_map(x, r));
    }
    plot::figure fig(fmt::format("\u03bb-map, r = {}: fixed point \u03bb\u221e = {:.6f}", o.r, inf),
                     {0, 0.62, "\u03bb"}, {0, 0.8, "f(\u03bb)"});
    fig.line(l, l, {0.6, 0.6, 0.6}, 1.2, "diagonal");
    fig.line(l, f, {0.1, 0.25, 0.8}, 2.0, "f");
    fig.points({inf}, {inf}, {0.8, 0.1, 0.1}, 5.0, "\u03bb\u221e");
    save_figure(fig, *figure_file);
  }
  out << text;
}

}  // namespace chatter::cli
