#include "periodic_command.hpp"

#include <fmt/format.h>

#include <ostream>

#include "chatter/analysis/periodic_orbits.hpp"
#include "cli_support.hpp"

namespace chatter::cli {

void setup_periodic(CLI::App& app, periodic_options& o) {
  app.add_option("--r", o.r, "Restitution coefficient, 0 < r < 1")->required();
  app.add_option("--kappa", o.kappa, "Give the orbits at this kappa (without: the table of bifurcation values)");
  app.add_option("--n-max", o.n_max, "Largest flight time n (1 to 1000)")->check(CLI::Range(1, 1000))->capture_default_str();
  app.footer(
      "Without --kappa: 'n,kappa_sn,kappa_pd,w' - the period-1 orbit with flight time n exists from kappa_sn(n) =\n"
      "n pi (1-r)/(1+r) and its stable branch period-doubles at kappa_pd(n); w = 2 r n / (1 + r).\n"
      "With --kappa: 'n,branch,tau,w,genuine,stable,mu1_re,mu1_im,mu2_re,mu2_im' for both branches (lower:\n"
      "sin 2 pi tau < 0), the multipliers being the eigenvalues of the Jacobian of P; genuine = 0 where the\n"
      "flight would touch the table before s = n (then no stability is given).");
}

void run_periodic(const periodic_options& o, std::ostream& out) {
  const double r = parse_r<double>(o.r);
  std::string text;
  if (o.kappa.empty()) {
    text = "n,kappa_sn,kappa_pd,w\n";
    for (int n = 1; n <= o.n_max; ++n) {
      text += fmt::format("{},{},{},{}\n", n, format_real(saddle_node_kappa(n, r)),
                          format_real(period_doubling_kappa(n, r)), format_real(2 * r * n / (1 + r)));
    }
  } else {
    const impact_map<double> map(parameters<double>(parse_kappa<double>(o.kappa), r));
    text = "n,branch,tau,w,genuine,stable,mu1_re,mu1_im,mu2_re,mu2_im\n";
    for (int n = 1; n <= o.n_max; ++n) {
      for (const period_one_orbit<double>& p : period_one_orbits(map, n)) {
        text += fmt::format("{},{},{},{},{},", n, p.lower_branch ? "lower" : "upper", format_real(p.x.tau),
                            format_real(p.x.w), p.genuine ? 1 : 0);
        if (p.genuine) {
          text += fmt::format("{},{},{},{},{}\n", p.stable ? 1 : 0, format_real(p.multipliers[0].real()),
                              format_real(p.multipliers[0].imag()), format_real(p.multipliers[1].real()),
                              format_real(p.multipliers[1].imag()));
        } else {
          text += ",,,,\n";
        }
      }
    }
  }
  out << text;
}

}  // namespace chatter::cli
