#include "map_command.hpp"

#include <cstdint>
#include <istream>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {

void setup_map(CLI::App& app, map_options& o) {
  add_kappa(app, o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0)")->required();
  add_r(app, o.r)->required();
  app.add_flag("--inverse", o.inverse, "Apply the backward map P^-1 instead of P");
  add_precision(app, o.precision);
  add_figure(app, o.plot, "Draw the states (grey) and their images (blue) in the (tau mod 1, w) plane");
  app.footer(
      "Reads states 'tau,w' one per line from standard input (an optional first line 'tau,w' is a header; blank\n"
      "lines are skipped) and writes 'tau,w,tau_next,w_next,event' (with --inverse: tau_prev,w_prev) with the\n"
      "digits that round-trip the precision. Phases are absolute, not reduced mod 1. All input is checked before\n"
      "anything is written. Input: at most 1e7 lines of at most 1000 characters.");
}

void run_map(const map_options& o, std::istream& in, std::ostream& out) {
  with_precision(parse_precision("--precision", o.precision, {}), [&]<class Real>() {
    const impact_map<Real> map(parse_parameters<Real>(o.kappa, o.r));
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    const std::vector<impact_state<Real>> states = parse_states<Real>(read_lines(in));
    std::vector<double> x0, w0, x1, w1;
    std::string text = o.inverse ? "tau,w,tau_prev,w_prev,event\n" : "tau,w,tau_next,w_next,event\n";
    progress_bar bar(o.inverse ? "map --inverse" : "map");
    const auto total = static_cast<std::int64_t>(states.size());
    for (std::int64_t i = 0; i < total; ++i) {
      if (i % 4096 == 0) bar.update(i, total);
      const impact_state<Real>& x = states[static_cast<std::size_t>(i)];
      const step_result<Real> r = o.inverse ? map.backward(x) : map.forward(x);
      text += fmt::format("{},{},{},{},{}\n", format_real(x.tau), format_real(x.w), format_real(r.state.tau),
                          format_real(r.state.w), to_string(r.what));
      if (figure_file) {
        x0.push_back(static_cast<double>(reduce_phase(x.tau)));
        w0.push_back(static_cast<double>(x.w));
        x1.push_back(static_cast<double>(reduce_phase(r.state.tau)));
        w1.push_back(static_cast<double>(r.state.w));
      }
    }
    bar.update(total, total);
    bar.finish();
    if (figure_file) {
      double top = 0;
      for (double w : w0) top = std::max(top, w);
      for (double w : w1) top = std::max(top, w);
      plot::figure f(
          fmt::format("{}: \u03ba = {}, r = {}, {} states", o.inverse ? "P^-1" : "P", o.kappa, o.r, states.size()),
          {0, 1, "\u03c4 mod 1"}, {-0.02 * (top + 0.01), 1.05 * top + 0.01, "w"});
      f.points(x0, w0, {0.6, 0.6, 0.6}, 2.0, "states");
      f.points(x1, w1, {0.1, 0.25, 0.8}, 2.0, "images");
      save_figure(f, *figure_file);
    }
    out << text;
  });
}

}  // namespace chatter::cli
