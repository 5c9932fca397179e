#include "return_map_command.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "build_info.hpp"
#include "chatter/analysis/return_map.hpp"
#include "chatter/io/return_map_hdf5.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"
#include "run_team.hpp"

namespace chatter::cli {

namespace {

// kappa_hat's bracket is bisected to this many digits: the map's kappa are far coarser.
constexpr int threshold_digits = 12;

}  // namespace

void setup_return_map(CLI::App& app, return_map_options& o) {
  add_r(app, o.r, "Restitution coefficient, 0 < r < 1, or a grid A:B:N of them (the map's rows)")->required();
  add_kappa(app, o.kappa, "One kappa (> 1) or a grid A:B:N of them (the map's columns)")->required();
  add_count(app, "--max-impacts", o.max_impacts, 0, 1000000000,
            "R_max: larger return numbers count as no return (0 to 1e9)")
      ->capture_default_str();
  add_max_digits(app, o.max_digits, "Each cell");
  add_threads(app, o.threads, "the thresholds and the cells");
  add_output(app, "--out", o.out, "Write the map here: CSV, or HDF5 if the name ends in .h5");
  add_output(app, "--rows", o.rows,
             "Also write one row per r here (CSV 'r,kappa_hat,computed,returned,no_return,undecided,returned_percent,"
             "median_R,max_R': the computed cells and how they ended)");
  add_figure(app, o.plot, "Draw the map (kappa across, r up) with the curve kappa_hat(r) as PNG or SVG");
  app.footer(
      "Every value is proven on balls (Arb), as with return-number and threshold --precision auto: kappa and r are\n"
      "the decimals as typed, and the grid points of A:B:N are A + i (B - A) / (N - 1), enclosed at each working\n"
      "precision. Each r first gets kappa_hat(r) enclosed to 12 digits; a cell is computed only where its kappa\n"
      "is proven above that bracket. Writes CSV 'r,kappa,kappa_hat,cell,R,period,tau_inf,tau_inf_radius,digits,\n"
      "impacts,reason', a row a cell, r by r:\n"
      "  kappa_hat     the digits that the bracket of kappa_hat(r) proves\n"
      "  cell          returned (R proven), no-return (proven: R > R_max), undecided (not decided within\n"
      "                --max-digits), below-threshold or at-threshold (kappa proven below the bracket, or inside\n"
      "                it: not computed; below kappa_hat the paper has R = 0, the trajectory chattering at once)\n"
      "  R, period, tau_inf   the return number, the periods of the motion with repeated chattering, the\n"
      "                accumulation point where the ball comes to rest (every digit shown proven) and its radius\n"
      "  digits, impacts, reason   the deciding (or last) run's working digits and explicit impacts; why it was\n"
      "                undecided\n"
      "The HDF5 file holds the same as arrays [r][kappa] (docs/cli.md). Under mpirun the thresholds and the cells\n"
      "are shared among the ranks; rank 0 writes.");
}

namespace {

struct map_counts {
  std::int64_t computed = 0, returned = 0, no_return = 0, undecided = 0, below = 0, inside = 0;
  int most_digits = 0;
};

map_counts count(const return_map& m, std::size_t kappa_count) {
  map_counts n;
  for (std::size_t i = 0; i < m.kappa_hat.size(); ++i) {
    const return_map_row row = row_summary(m, i, kappa_count);
    n.computed += row.computed;
    n.returned += row.returned;
    n.no_return += row.no_return;
    n.undecided += row.undecided;
  }
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    n.below += m.place[c] == threshold_place::below;
    n.inside += m.place[c] == threshold_place::inside;
    if (m.place[c] == threshold_place::above) n.most_digits = std::max(n.most_digits, m.cells[c].digits);
  }
  return n;
}

// The proven digits of kappa_hat(r): the common prefix of the bracket's ends.
std::string kappa_hat_text(const proven_threshold& t) {
  const precision_scope<ball> scope(static_cast<unsigned>(t.digits));
  return common_decimal_prefix(bracket_end_text(t.below, threshold_digits), bracket_end_text(t.above, threshold_digits))
      .text;
}

std::string csv(const return_map_settings& s, const return_map& m) {
  fmt::memory_buffer text;
  fmt::format_to(std::back_inserter(text),
                 "r,kappa,kappa_hat,cell,R,period,tau_inf,tau_inf_radius,digits,impacts,reason\n");
  std::vector<std::string> kappa;
  for (const decimal_parameter& k : s.kappa) kappa.push_back(decimal_parameter_text(k));
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const std::string r = decimal_parameter_text(s.r[i]), kappa_hat = kappa_hat_text(m.kappa_hat[i]);
    for (std::size_t j = 0; j < s.kappa.size(); ++j) {
      const std::size_t c = i * s.kappa.size() + j;
      const proven_return& x = m.cells[c];
      const map_cell what = cell_of(m.place[c], x);
      const bool ret = what == map_cell::returned, computed = m.place[c] == threshold_place::above;
      std::string reason = x.reason;
      std::replace(reason.begin(), reason.end(), ',', ';');
      fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{},{},{},{},{},{}\n", r, kappa[j], kappa_hat,
                     to_string(what), ret ? std::to_string(x.R) : "", ret ? std::to_string(x.period) : "",
                     ret ? proven_value_text(x.tau_inf) : "", ret ? radius_text(x.tau_inf) : "",
                     computed ? std::to_string(x.digits) : "", computed ? std::to_string(x.impacts) : "", reason);
    }
  }
  return fmt::to_string(text);
}

std::string rows_csv(const return_map_settings& s, const return_map& m) {
  std::string text = "r,kappa_hat,computed,returned,no_return,undecided,returned_percent,median_R,max_R\n";
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const return_map_row row = row_summary(m, i, s.kappa.size());
    auto value = [](std::int64_t x) { return x < 0 ? std::string() : std::to_string(x); };
    text += fmt::format("{},{},{},{},{},{},{},{},{}\n", decimal_parameter_text(s.r[i]), kappa_hat_text(m.kappa_hat[i]),
                        row.computed, row.returned, row.no_return, row.undecided,
                        row.computed > 0 ? fmt::format("{:.1f}", 100.0 * static_cast<double>(row.returned) /
                                                                     static_cast<double>(row.computed))
                                         : "",
                        value(row.median_R), value(row.max_R));
  }
  return text;
}

hdf5_return_map hdf5_of(const return_map_options& o, const return_map_settings& s, const return_map& m) {
  hdf5_return_map h;
  for (const decimal_parameter& r : s.r) h.r.push_back(r.estimate());
  for (const decimal_parameter& k : s.kappa) h.kappa.push_back(k.estimate());
  for (const proven_threshold& t : m.kappa_hat) {
    h.kappa_hat_below.push_back(lower_double(t.below));
    h.kappa_hat_above.push_back(upper_double(t.above));
  }
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const proven_return& x = m.cells[c];
    const map_cell what = cell_of(m.place[c], x);
    const bool ret = what == map_cell::returned;
    h.cell.push_back(static_cast<std::int8_t>(what));
    h.R.push_back(ret ? x.R : -1);
    h.period.push_back(ret ? x.period : -1);
    h.tau_inf.push_back(ret ? static_cast<double>(x.tau_inf) : std::nan(""));
    h.digits.push_back(m.place[c] == threshold_place::above ? x.digits : 0);
  }
  h.attributes = {{"chatter_version", version_line()},
                  {"command_line", invocation()},
                  {"r_grid", o.r},
                  {"kappa_grid", o.kappa},
                  {"max_impacts", std::to_string(o.max_impacts)},
                  {"max_digits", std::to_string(o.max_digits)},
                  {"cell_codes", "0 returned, 1 no-return, 2 undecided, 3 below-threshold, 4 at-threshold"}};
  return h;
}

// Colours from short returns (light) to long ones (dark), one a decade of R.
constexpr std::array<plot::rgb, 6> decade_colors{{{0.99, 0.91, 0.14},
                                                  {0.48, 0.82, 0.32},
                                                  {0.13, 0.57, 0.55},
                                                  {0.23, 0.32, 0.55},
                                                  {0.27, 0.00, 0.33},
                                                  {0.05, 0.00, 0.10}}};

void draw(const return_map_options& o, const return_map_settings& s, const return_map& m, const map_counts& n,
          output_file& file) {
  const std::size_t nk = s.kappa.size(), nr = s.r.size();
  const double k0 = s.kappa.front().estimate(), k1 = s.kappa.back().estimate();
  const double r0 = s.r.front().estimate(), r1 = s.r.back().estimate();
  const double dk = (k1 - k0) / static_cast<double>(nk - 1), dr = (r1 - r0) / static_cast<double>(nr - 1);
  plot::figure f(fmt::format("proven return number R(κ, r), R_max = {}: {} of {} computed cells proven", o.max_impacts,
                             n.returned + n.no_return, n.computed),
                 {std::min(k0, k1) - std::abs(dk) / 2, std::max(k0, k1) + std::abs(dk) / 2, "κ"},
                 {std::min(r0, r1) - std::abs(dr) / 2, std::max(r0, r1) + std::abs(dr) / 2, "r"}, 1400, 800);
  f.legend_beside();
  struct layer {
    std::vector<double> k, r;
  };
  // Decade d holds R from 10^d to 10^(d+1) - 1 (the first from 0); the last one up to R_max.
  auto decade = [](std::int64_t R) {
    return R < 10 ? std::size_t{0} : static_cast<std::size_t>(std::floor(std::log10(static_cast<double>(R))));
  };
  std::size_t decades = decade(o.max_impacts) + 1;
  if (decades > 1 && std::pow(10.0, static_cast<double>(decades - 1)) == static_cast<double>(o.max_impacts)) {
    --decades;  // R_max = 10^d joins the decade below it
  }
  decades = std::min(decade_colors.size(), decades);
  std::vector<layer> by_decade(decades);
  layer none, undecided, below, inside;
  for (std::size_t c = 0; c < m.cells.size(); ++c) {
    const double k = s.kappa[c % nk].estimate(), r = s.r[c / nk].estimate();
    layer* to = nullptr;
    switch (cell_of(m.place[c], m.cells[c])) {
      case map_cell::returned: {
        to = &by_decade[std::min(decade(m.cells[c].R), decades - 1)];
        break;
      }
      case map_cell::no_return:
        to = &none;
        break;
      case map_cell::undecided:
        to = &undecided;
        break;
      case map_cell::below:
        to = &below;
        break;
      case map_cell::inside:
        to = &inside;
        break;
    }
    to->k.push_back(k);
    to->r.push_back(r);
  }
  const double w = std::abs(dk), h = std::abs(dr);
  for (std::size_t d = 0; d < decades; ++d) {
    const auto from = d == 0 ? 0L : static_cast<long>(std::pow(10, d));
    const std::string label = d + 1 < decades ? fmt::format("R {}–{}", from, static_cast<long>(std::pow(10, d + 1)) - 1)
                                              : fmt::format("R {}–{}", from, o.max_impacts);
    f.cells(by_decade[d].k, by_decade[d].r, w, h, decade_colors[d], label);
  }
  f.cells(none.k, none.r, w, h, {0.75, 0.1, 0.1}, "no return");
  if (!undecided.k.empty()) f.cells(undecided.k, undecided.r, w, h, {0.95, 0.55, 0.15}, "undecided");
  f.cells(below.k, below.r, w, h, {0.88, 0.88, 0.88}, "κ < κ̂(r)");
  if (!inside.k.empty()) f.cells(inside.k, inside.r, w, h, {0.6, 0.6, 0.6}, "κ at κ̂(r)");
  std::vector<double> kh, rh;
  for (std::size_t i = 0; i < nr; ++i) {
    kh.push_back(static_cast<double>(m.kappa_hat[i].above));
    rh.push_back(s.r[i].estimate());
  }
  f.line(kh, rh, {0, 0, 0}, 2.0, "κ̂(r)");
  save_figure(f, file);
}

}  // namespace

void run_return_map(const return_map_options& o, std::ostream& out) {
  return_map_settings s;
  s.r = parse_decimal_values("--r", o.r, true, valid_r_enclosure, parameters<double>::r_rule);
  s.kappa = parse_decimal_values("--kappa", o.kappa, true, lifts_off_enclosure, lift_off_rule);
  s.max_return = o.max_impacts;
  s.ladder = precision_ladder{o.max_digits, 0};
  s.threshold_digits = threshold_digits;
  const double cells = static_cast<double>(s.r.size()) * static_cast<double>(s.kappa.size());
  if (cells > static_cast<double>(max_decimal_grid)) {
    throw error(fmt::format("--r '{}' and --kappa '{}': {} x {} = {:.3g} cells, more than {:.0e}", o.r, o.kappa,
                            s.r.size(), s.kappa.size(), cells, static_cast<double>(max_decimal_grid)));
  }
  const double impacts = cells * static_cast<double>(o.max_impacts + 1);
  if (impacts > max_proven_impacts) {
    throw error(fmt::format("--max-impacts {} over {} cells: {:.3g} impacts, more than the limit of {:.0e} on balls",
                            o.max_impacts, cells, impacts, max_proven_impacts));
  }
  if (!o.plot.empty() && (s.r.size() < 2 || s.kappa.size() < 2)) {
    throw error("--plot '" + o.plot + "': the map needs grids --r A:B:N and --kappa A:B:N with N >= 2");
  }
  require_work_for_team(static_cast<std::int64_t>(cells), "cells of the map");
  const bool hdf5 = o.out.size() > 3 && o.out.compare(o.out.size() - 3, 3, ".h5") == 0;
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  std::unique_ptr<output_file> rows_file = o.rows.empty() ? nullptr : open_output(o.rows);
  const sweep_workers workers = sweep_workers_for(o.threads);
  progress_bar threshold_bar("threshold");
  std::vector<proven_threshold> kappa_hat = naming_r(
      o.r, static_cast<std::int64_t>(s.r.size()),
      [&](std::int64_t i) { return s.r[static_cast<std::size_t>(i)].estimate(); },
      [&] {
        return return_map_thresholds(s, workers,
                                     [&](std::int64_t done, std::int64_t total) { threshold_bar.update(done, total); });
      });
  threshold_bar.finish();
  progress_bar cell_bar("return-map");
  const return_map m = proven_return_map(s, std::move(kappa_hat), workers,
                                         [&](std::int64_t done, std::int64_t total) { cell_bar.update(done, total); });
  cell_bar.finish();
  const map_counts n = count(m, s.kappa.size());
  if (figure_file) draw(o, s, m, n, *figure_file);
  // The files first: one that fails then stops the run before standard output has any of it.
  if (rows_file) {
    rows_file->stream() << rows_csv(s, m);
    rows_file->commit();
  }
  if (hdf5) {
    if (!file->discarded()) write_hdf5(file->temporary_path(), hdf5_of(o, s, m));
  } else {
    const std::string text = csv(s, m);
    std::ostream& sink = file ? file->stream() : out;
    sink << text;
  }
  if (file) file->commit();
  std::cerr << fmt::format(
      "return-map: {} r x {} kappa = {} cells: {} above kappa_hat(r) computed, {} proven ({} returned, {} no return "
      "within R_max = {}), {} undecided; {} below kappa_hat, {} at it; up to {} digits\n",
      s.r.size(), s.kappa.size(), m.cells.size(), n.computed, n.returned + n.no_return, n.returned, n.no_return,
      o.max_impacts, n.undecided, n.below, n.inside, n.most_digits);
}

}  // namespace chatter::cli
