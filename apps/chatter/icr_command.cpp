#include "icr_command.hpp"

#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "chatter/analysis/chattering_entry.hpp"
#include "chatter/analysis/chattering_region.hpp"
#include "chatter/analysis/chattering_region_border.hpp"
#include "chatter/io/curve_text.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {

void setup_icr(CLI::App& app, icr_options& o) {
  add_kappa(app, o.kappa, "Peak table acceleration in units of g (>= kappa_hat for the region to exist)")->required();
  add_r(app, o.r)->required();
  add_count(app, "--levels", o.levels, 1, 5000,
            "Backward iterates of the manifold to search for its return to w = 0 (1 to 5000; default: enough for r, "
            "208 at r = 0.8)");
  CLI::Option* test =
      app.add_flag("--test", o.test, "Read states 'tau,w' from stdin and tell for each whether it lies in the region");
  CLI::Option* preimages = add_count(app, "--preimages", o.preimages, 0, 20,
                                     "Write the entry index (0: in the region, j: in its j-th pre-image) on a grid of "
                                     "states, up to this j (0 to 20)")
                               ->excludes(test);
  add_text(app, "--grid", o.grid, "Cells NXxNY of --preimages: one period of phase from tau_C, w in (0, --w-max]")
      ->capture_default_str()
      ->needs(preimages);
  add_text(app, "--w-max", o.w_max, "Top of the grid and of the figure")->capture_default_str();
  add_precision(app, o.precision);
  add_threads(app, o.threads, "--preimages")->needs(preimages);
  add_figure(app, o.plot, "Draw the region's border (and with --preimages the grid, coloured by index)");
  app.footer(
      "The region: states between the zero-velocity line and the arc of the invariant manifold from (tau_D, 0) back "
      "to\n"
      "its first return to w = 0 at (tau_C, 0); it exists for kappa >= kappa_hat. Writes its border 'tau,phase,w'\n"
      "(absolute tau from tau_D down to tau_C) with tau_C and the area on stderr; with --test the rows\n"
      "'tau,w,border,dynamic,entry' (inside by the border, inside by the dynamics: the ball comes to rest before the\n"
      "next detachment instant; entry: impacts before the orbit enters the region, -1 if not within 20, -2 if\n"
      "undecided: the orbit escapes the precision or reaches the safety cap first); with --preimages J the rows\n"
      "'phase,w,entry' of the grid (-1: not within J impacts, -2: undecided).");
}

namespace {

std::pair<int, int> parse_cells(const std::string& text) {
  const auto x = text.find('x');
  auto whole = [&](const std::string& part) { return static_cast<int>(parse_whole("--grid", part, 1, 4000)); };
  if (x == std::string::npos) throw error("--grid '" + text + "': expected NXxNY, for example 480x240");
  return {whole(text.substr(0, x)), whole(text.substr(x + 1))};
}

}  // namespace

void run_icr(const icr_options& o, std::istream& in, std::ostream& out) {
  with_precision(parse_precision("--precision", o.precision, {}), [&]<class Real>() {
    const parameters<Real> p = parse_parameters<Real>(o.kappa, o.r);
    if (!(p.kappa() > Real(1)))
      throw error("--kappa '" + o.kappa + "': the region needs a detachment phase, kappa > 1");
    const double w_max = parse_checked<double>("--w-max", o.w_max, is_positive, positive_rule);
    const auto [nx, ny] = parse_cells(o.grid);
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    std::vector<impact_state<Real>> states;
    if (o.test) states = parse_states<Real>(read_lines(in));
    const impact_map<Real> map(p);
    const auto icr = find_chattering_region(map, o.levels);
    if (!icr) {
      throw error(no_chattering_region_text(argument_style::option, o.kappa,
                                            o.levels > 0 ? o.levels : chattering_region_levels(map, Real(1) / 1000)));
    }
    const double tau_c = static_cast<double>(icr->tau_c);
    const zeno_map<Real> exact(map, zeno_policy::resolve);  // the region is that of the exact motion
    std::string text;
    std::vector<int> grid;
    if (o.test) {
      text = "tau,w,border,dynamic,entry\n";
      for (const impact_state<Real>& x : states) {
        const bool dynamic = chatters_before_detachment(exact, x, 1000000).in_region();
        const chattering_entry_result<Real> e = chattering_entry(exact, x, 20);
        text += fmt::format("{},{},{},{},{}\n", format_real(x.tau), format_real(x.w), icr->contains(x) ? 1 : 0,
                            dynamic ? 1 : 0, entry_code(e));
      }
    } else if (o.preimages >= 0) {
      progress_bar bar("icr");
      grid = entry_index_grid(exact, tau_c, tau_c + 1, w_max, nx, ny, o.preimages, thread_count(o.threads),
                              [&](std::int64_t done, std::int64_t rows) { bar.update(done, rows); });
      text = "phase,w,entry\n";
      for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
          const double t = tau_c + (i + 0.5) / nx;
          text += fmt::format("{},{},{}\n", format_real(t - std::floor(t)), format_real(w_max * (j + 0.5) / ny),
                              grid[static_cast<std::size_t>(j) * nx + i]);
        }
      }
    } else {
      text = "tau,phase,w\n";
      for (const impact_state<Real>& x : icr->arc) {
        text += fmt::format("{},{},{}\n", format_real(x.tau), format_real(reduce_phase(x.tau)), format_real(x.w));
      }
    }
    if (figure_file) {
      const double from = std::floor((tau_c - 0.02) * 20) / 20;  // the region whole: tau_C < tau_D < tau_C + 1
      plot::figure f(
          fmt::format("invariant chattering region{}, \u03ba = {}, r = {}",
                      o.preimages > 0 ? fmt::format(" and its first {} pre-images", o.preimages) : "", o.kappa, o.r),
          {from, from + 1, "\u03c4 (periods; the region spans from \u03c4C to \u03c4D)"}, {0, w_max, "w"});
      const std::vector<plot::rgb> colours = {
          {0.15, 0.3, 0.75}, {0.95, 0.55, 0.1}, {0.2, 0.65, 0.25}, {0.8, 0.15, 0.15}, {0.55, 0.35, 0.7}};
      for (int index = 0; index <= o.preimages; ++index) {
        std::vector<double> x, y;
        for (int j = 0; j < ny; ++j) {
          for (int i = 0; i < nx; ++i) {
            if (grid[static_cast<std::size_t>(j) * nx + i] != index) continue;
            const double t = tau_c + (i + 0.5) / nx;
            x.push_back(t - std::floor(t - from));
            y.push_back(w_max * (j + 0.5) / ny);
          }
        }
        f.points(x, y, colours[static_cast<std::size_t>(index) % colours.size()], 1.6,
                 index == 0 ? "ICR" : fmt::format("P^-{}(ICR)", index));
      }
      std::vector<double> x, y;
      for (const impact_state<Real>& q : icr->arc) {
        x.push_back(static_cast<double>(q.tau));
        y.push_back(static_cast<double>(q.w));
      }
      f.line(x, y, {0, 0, 0}, 1.5, "border (manifold)");
      save_figure(f, *figure_file);
    }
    std::cerr << fmt::format("icr: tau_C = {} (phase {}), tau_D = {}, area {:.6g}, border of {} points\n",
                             format_real(icr->tau_c), format_real(reduce_phase(icr->tau_c)), format_real(icr->tau_d),
                             icr->area(), icr->arc.size());
    out << text;
  });
}

}  // namespace chatter::cli
