#include "periodic_command.hpp"

#include <cmath>
#include <memory>
#include <ostream>
#include <utility>

#include <fmt/format.h>

#include "chatter/analysis/periodic_orbits.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"

namespace chatter::cli {

void setup_periodic(CLI::App& app, periodic_options& o) {
  add_r(app, o.r)->required();
  CLI::Option* kappa =
      add_kappa(app, o.kappa, "Give the orbits at this kappa (without: the table of bifurcation values)");
  CLI::Option* orbit = add_text(app, "--orbit", o.orbit,
                                "With --kappa and --from: an orbit of P impacts in M periods (P:M), by Newton's method")
                           ->needs(kappa);
  CLI::Option* from = add_text(app, "--from", o.from, "Start TAU,W of --orbit's Newton iteration")->needs(orbit);
  orbit->needs(from);
  add_figure(app, o.plot, "Without --kappa: draw where each stripe n exists and is stable (PNG or SVG)")
      ->excludes(kappa);
  add_count(app, "--n-max", o.n_max, 1, 1000, "Largest flight time n (1 to 1000)")
      ->capture_default_str()
      ->excludes(orbit);
  app.footer(
      "Without --kappa: 'n,kappa_sn,kappa_pd,w' - the period-1 orbit with flight time n exists from kappa_sn(n) =\n"
      "n pi (1-r)/(1+r) and its stable branch period-doubles at kappa_pd(n); w = 2 r n / (1 + r).\n"
      "With --kappa: 'n,branch,tau,w,genuine,stable,mu1_re,mu1_im,mu2_re,mu2_im' for both branches (lower:\n"
      "sin 2 pi tau < 0), the multipliers being the eigenvalues of the Jacobian of P; genuine = 0 where the\n"
      "flight would touch the table before s = n (then no stability is given).");
}

namespace {

// "A:B" or "A,B" -> two fields.
std::pair<std::string, std::string> split_two(const std::string& text, char sep, const std::string& option) {
  const auto at = text.find(sep);
  if (at == std::string::npos || text.find(sep, at + 1) != std::string::npos) {
    throw error(option + " '" + text + "': expected two values separated by '" + std::string(1, sep) + "'");
  }
  return {text.substr(0, at), text.substr(at + 1)};
}

int whole(const std::string& text, const std::string& option, int lo, int hi) {
  return static_cast<int>(parse_whole(option, text, lo, hi));
}

}  // namespace

void run_periodic(const periodic_options& o, std::ostream& out) {
  const double r = parse_r<double>(o.r);
  std::string text;
  if (!o.plot.empty() && !o.kappa.empty()) throw error("--plot goes with the table (no --kappa)");
  if (!o.orbit.empty() || !o.from.empty()) {
    if (o.orbit.empty() || o.from.empty() || o.kappa.empty()) throw error("--orbit needs --kappa and --from");
    const auto [p_text, m_text] = split_two(o.orbit, ':', "--orbit");
    const int p = whole(p_text, "--orbit", 1, 10000);
    const int m = whole(m_text, "--orbit", 0, 1000000);
    const auto [tau_text, w_text] = split_two(o.from, ',', "--from");
    const impact_map<double> map(parameters<double>(parse_kappa<double>(o.kappa), r));
    const impact_state<double> from{parse_option<double>("--from", tau_text), parse_velocity<double>("--from", w_text)};
    const periodic_orbit<double> orbit = [&] {
      try {
        return find_periodic_orbit(map, from, p, m);
      } catch (const error& e) {
        throw error("--orbit " + o.orbit + " --from '" + o.from + "': " + e.what());
      }
    }();
    text = "tau,w,impacts,periods,mu1_re,mu1_im,mu2_re,mu2_im,residual,iterations\n";
    text += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", format_real(orbit.x.tau), format_real(orbit.x.w), p, m,
                        format_real(orbit.multipliers[0].real()), format_real(orbit.multipliers[0].imag()),
                        format_real(orbit.multipliers[1].real()), format_real(orbit.multipliers[1].imag()),
                        format_real(orbit.residual), orbit.iterations);
    out << text;
    return;
  }
  if (o.kappa.empty()) {
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    if (figure_file) {
      const double last = period_doubling_kappa(o.n_max, r);
      plot::figure f(fmt::format("stable period-1 orbits with flight time n: kappa_sn(n) to kappa_pd(n), r = {}", o.r),
                     {0, last * 1.05, "\u03ba"}, {0, o.n_max + 1.0, "flight time n"});
      for (int n = 1; n <= o.n_max; ++n) {
        f.line({saddle_node_kappa(n, r), period_doubling_kappa(n, r)}, {double(n), double(n)}, {0.1, 0.25, 0.8}, 4.0);
      }
      save_figure(f, *figure_file);
    }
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
