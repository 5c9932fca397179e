#include "discontinuity_command.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "chatter/analysis/curve_crossings.hpp"
#include "chatter/analysis/discontinuity_sets.hpp"
#include "chatter/analysis/invariant_manifold.hpp"
#include "chatter/sweep/parallel.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {

void setup_discontinuity(CLI::App& app, discontinuity_options& o) {
  add_kappa(app, o.kappa, "Peak table acceleration in units of g, > 1")->required();
  add_r(app, o.r)->required();
  add_count(app, "--k", o.k, 1, 60, "Largest k: the sets for k = 1..K (1 to 60)")->capture_default_str();
  add_count(app, "--k-f", o.k_f, 1, 60, "Largest k of F^k if it differs from --k (1 to 60)");
  add_choice(app, "--sets", o.sets, {"B", "F", "BF"},
             "Which families: B (P^-k of the zero-velocity line), F (P^k of it), or BF")
      ->capture_default_str();
  add_count(app, "--manifold-levels", o.manifold_levels, 0, 400,
            "Also track the invariant manifold with this many levels (set W in the output; 0: none)")
      ->capture_default_str();
  add_curve_options(app, o.curve, "0.5");
  add_precision(app, o.precision);
  add_threads(app, o.threads);
  add_output(app, "--crossings", o.crossings, "Write where each B^j crosses each F^k (the points H) to this CSV file");
  add_figure(app, o.plot, "Draw the sets in the (tau mod 1, w) plane (PNG or SVG)");
  app.footer(
      "Writes 'set,k,branch,s,tau,phase,w': for each set (B, F, and W for the manifold) and k, the tracked points in\n"
      "order of the seed parameter s (the phase tau in (tau_D, tau_A) of the zero-velocity point, or the manifold's\n"
      "sigma), split into branches at discontinuities. B^k emanates from (tau_D, 0), F^k from (tau_A, 0) and ends at\n"
      "P^k(tau_D, 0). --crossings writes 'b_k,f_k,phase,w,s_b,s_f', accurate to the tracking (about step^2).");
}

void run_discontinuity(const discontinuity_options& o, std::ostream& out) {
  with_precision(parse_precision("--precision", o.precision, {}), [&]<class Real>() {
    const parameters<Real> p = parse_parameters<Real>(o.kappa, o.r);
    if (!(p.kappa() > Real(1))) throw error("--kappa '" + o.kappa + "': the sets need a lift-off phase, kappa > 1");
    const curve_setup setup = parse_curve_options(o.curve, argument_style::option);
    std::unique_ptr<output_file> crossing_file = open_output(o.crossings);
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    const impact_map<Real> map(p);
    const bool with_b = o.sets.find('B') != std::string::npos;
    const bool with_f = o.sets.find('F') != std::string::npos;
    const int k_f = o.k_f > 0 ? o.k_f : o.k;
    if (o.k_f > 0 && !with_f) throw error("--k-f goes with --sets F or BF");
    progress_bar bar("discontinuity");
    discontinuity_request request;
    request.backward = with_b ? o.k : 0;
    request.forward = with_f ? k_f : 0;
    request.manifold_levels = o.manifold_levels;
    request.view = setup.view;
    request.tracking = setup.tracking;
    const discontinuity_family<Real> sets = discontinuity_sets(
        map, request, thread_count(o.threads), [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
    const std::vector<tracked_curve<Real>>& b = sets.backward;
    const std::vector<tracked_curve<Real>>& f = sets.forward;
    std::string text = "set,k,branch,s,tau,phase,w\n";
    for (int k = 1; k <= std::max(o.k, k_f); ++k) {
      if (with_b && k <= o.k) append_curve_rows(text, fmt::format("B,{},", k), b[k - 1]);
      if (with_f && k <= k_f) append_curve_rows(text, fmt::format("F,{},", k), f[k - 1]);
    }
    if (sets.manifold) append_curve_rows(text, "W,0,", *sets.manifold);
    std::size_t crossing_count = 0;
    if (crossing_file || figure_file) {
      std::string rows = "b_k,f_k,phase,w,s_b,s_f\n";
      std::vector<double> hx, hy;
      if (with_b && with_f) {
        for (int j = 1; j <= o.k; ++j) {
          for (int k = 1; k <= k_f; ++k) {
            for (const curve_crossing& h : curve_crossings(b[j - 1], f[k - 1], setup.view.w_span)) {
              rows += fmt::format("{},{},{},{},{},{}\n", j, k, h.phase, h.w, h.s_a, h.s_b);
              hx.push_back(h.phase - std::floor(h.phase - setup.phase_from));
              hy.push_back(h.w);
              ++crossing_count;
            }
          }
        }
      }
      if (crossing_file) {
        crossing_file->stream() << rows;
        crossing_file->commit();
      }
      if (figure_file) {
        const std::string f_range = k_f == o.k ? "" : k_f == 1 ? " (F^1 only)" : fmt::format(" (F: k = 1..{})", k_f);
        plot::figure fig(fmt::format("discontinuity sets{}{}, k = 1..{}{}, \u03ba = {}, r = {}", with_b ? " B^k" : "",
                                     with_f ? " F^k" : "", o.k, f_range, o.kappa, o.r),
                         {setup.phase_from, setup.phase_from + setup.phase_span, "\u03c4 mod 1"},
                         {setup.w_min, setup.view.w_max, "w"});
        // B^k coloured by k (the paper's Figs. 15-17: B^1 blue, B^2 orange, B^3 green, B^4 red), F^k grey.
        const std::vector<plot::rgb> palette = {
            {0.12, 0.47, 0.71}, {1.0, 0.5, 0.05},   {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16}, {0.58, 0.4, 0.74},
            {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.5, 0.5, 0.5},    {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};
        for (int k = 1; k <= k_f; ++k) {
          if (with_f)
            add_curve(fig, f[k - 1], {0.6, 0.6, 0.6}, 1.0, setup.phase_from, k == 1 ? (k_f == 1 ? "F^1" : "F^k") : "");
        }
        for (int k = o.k; k >= 1; --k) {  // B^1 on top: the higher sets accumulate onto it
          if (with_b) {
            add_curve(fig, b[k - 1], palette[static_cast<std::size_t>(k - 1) % palette.size()], k == 1 ? 1.8 : 1.0,
                      setup.phase_from, k <= 4 ? fmt::format("B^{}", k) : "");
          }
        }
        if (sets.manifold) add_curve(fig, *sets.manifold, {0, 0, 0}, 1.6, setup.phase_from, "manifold");
        if (!hx.empty()) fig.points(hx, hy, {0.85, 0.0, 0.0}, 2.5, "B^j \u2229 F^k");
        save_figure(fig, *figure_file);
      }
    }
    std::int64_t points = 0, jumps = 0, truncated = 0;
    auto tally = [&](const tracked_curve<Real>& c) {
      points += c.points();
      jumps += c.jumps;
      truncated += c.truncated ? 1 : 0;
    };
    for (const auto& c : b) tally(c);
    for (const auto& c : f) tally(c);
    if (sets.manifold) tally(*sets.manifold);
    std::cerr << fmt::format(
        "discontinuity: {} points, {} discontinuities within the sets{}{}\n", points, jumps,
        crossing_file || figure_file ? fmt::format(", {} crossings of B^j and F^k", crossing_count) : "",
        truncated > 0 ? fmt::format("; {} curves reached the budget of points or evaluations and are coarser than "
                                    "--step (lower --w-max or --k)",
                                    truncated)
                      : "");
    out << text;
  });
}

}  // namespace chatter::cli
