#include "threshold_command.hpp"

#include <cmath>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "chatter/analysis/proven_threshold.hpp"
#include "chatter/analysis/threshold.hpp"
#include "chatter/plot/figure.hpp"
#include "chatter/sweep/parallel.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"
#include "run_team.hpp"

namespace chatter::cli {

void setup_threshold(CLI::App& app, threshold_options& o) {
  add_r(app, o.r, "Restitution coefficient, 0 < r < 1, or a grid A:B:N of them (the curve; N at most 1e6)")->required();
  add_precision(app, o.precision, {.mpfr_digits = true, .proven = true});
  add_max_digits(app, o.max_digits);
  add_count(app, "--digits", o.digits, 1, 100000,
            "Bisect to this many significant digits, 1 to 100000 (default: what the precision supports)");
  add_threads(app, o.threads, "a grid of r");
  add_part(app, o.part, "r grid");
  add_output(app, "--out", o.out, "Write the CSV here instead of standard output");
  add_figure(app, o.plot, "Draw the curve kappa_hat(r) (needs --r A:B:N) as PNG or SVG");
  app.footer(
      "kappa_hat(r): below it the trajectory from the detachment point (tau_D, 0) chatters and comes to rest\n"
      "strictly before the next detachment instant tau_D + 1; above it an impact falls after tau_D + 1. Each kappa\n"
      "is decided with the exact map, impact by impact; kappa_hat is bisected from the first change of side on a\n"
      "grid of step 1/64 above 1. Writes CSV 'r,kappa_hat,digits,below,above,evaluations': kappa_hat is the common\n"
      "decimal prefix of the final bracket [below, above] (digits significant digits), evaluations the predicate's\n"
      "evaluations. The bracket is that of the predicate as computed: rounding in the orbit can move its last\n"
      "digit or two, so check them against a second precision (quad and mpfr:60 agree to 32 digits at r = 0.8).\n"
      "r is read in the chosen precision (so 0.8 is the nearest double in double, the nearest quad in quad).\n"
      "\n"
      "--precision auto encloses kappa_hat on balls (Arb): r is the decimal as typed, enclosed at each working\n"
      "precision (never rounded through double); every kappa of the bisection is decided on enclosures, so\n"
      "below and above are exact points on proven sides. Where a kappa next to kappa_hat is undecided, the\n"
      "bisection resumes from its proven bracket with twice the digits, up to --max-digits. --digits defaults to\n"
      "30 there; a column 'proven' is 1 iff the bracket reached them.");
}

namespace {

template <real_number Real>
void run_typed(const threshold_options& o, unsigned digits10, std::ostream& out) {
  const linear_grid<Real> grid =
      parse_value_or_grid<Real>("--r", o.r, parameters<Real>::valid_r, parameters<Real>::r_rule, max_decimal_grid);
  if (!o.plot.empty() && grid.n < 2) throw error("--plot '" + o.plot + "': the curve needs a grid --r A:B:N");
  const int bits = threshold_bits<Real>("--digits", o.digits, o.precision);
  const sweep_part part = parse_part(o.part, grid.n, "values of r");
  reject_plot_of_part(o.plot, part);
  const std::int64_t first = part.first(grid.n);
  const std::vector<Real> rs_part = part_of(grid.points(), part);
  const auto count = static_cast<std::int64_t>(rs_part.size());
  require_work_for_team(count, "values of r");
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  progress_bar bar("threshold");
  // One r: progress within its bisection; a grid: r by r.
  const std::vector<threshold_bracket<Real>> brackets = naming_r(
      o.r, grid.n, [&](std::int64_t i) { return static_cast<double>(grid[first + i]); },
      [&] {
        return kappa_hat_sweep<Real>(
            rs_part, bits, digits10, sweep_workers_for(o.threads),
            [&](std::int64_t done, std::int64_t total) { bar.update(done, total); },
            [&](double f) { bar.update_fraction(f); });
      });
  bar.finish();
  std::string text = "r,kappa_hat,digits,below,above,evaluations\n";
  std::vector<double> rs, ks;
  for (std::int64_t i = 0; i < count; ++i) {
    const threshold_bracket<Real>& b = brackets[static_cast<std::size_t>(i)];
    const Real& r = rs_part[static_cast<std::size_t>(i)];
    const std::string below = format_real(b.below), above = format_real(b.above);
    const auto [prefix, digits] = common_decimal_prefix(below, above);
    text += fmt::format("{},{},{},{},{},{}\n", format_real(r), prefix, digits, below, above, b.evaluations);
    rs.push_back(static_cast<double>(r));
    ks.push_back(static_cast<double>(b.estimate()));
  }
  if (figure_file) {
    double top = 1;
    for (double k : ks) top = std::max(top, k);
    plot::figure f(
        fmt::format("threshold κ̂(r): the detachment trajectory stops resting before τ_D + 1 ({})", o.precision),
        {0, 1, "r"}, {1, top + 0.1, "κ̂"});
    f.line(rs, ks, {0.1, 0.25, 0.8}, 2.0, "κ̂(r)");
    f.points(rs, ks, {0.1, 0.25, 0.8}, 2.5);
    f.points({0.8}, {1.225}, {0.8, 0.1, 0.1}, 5.0, "paper: 1.225 at r = 0.8");
    save_figure(f, *figure_file);
  }
  std::ostream& sink = file ? file->stream() : out;
  sink << text;
  if (file) file->commit();
}

void run_proven(const threshold_options& o, std::ostream& out) {
  const std::vector<decimal_parameter> whole =
      parse_decimal_values("--r", o.r, true, valid_r_enclosure, parameters<double>::r_rule);
  const sweep_part part = parse_part(o.part, static_cast<std::int64_t>(whole.size()), "values of r");
  reject_plot_of_part(o.plot, part);
  const std::vector<decimal_parameter> grid = part_of(whole, part);
  if (!o.plot.empty() && grid.size() < 2) throw error("--plot '" + o.plot + "': the curve needs a grid --r A:B:N");
  const int digits = o.digits > 0 ? o.digits : default_proven_threshold_digits;
  check_proven_threshold_digits("--digits", digits, "--max-digits", o.max_digits);
  const auto n = static_cast<std::int64_t>(grid.size());
  require_work_for_team(n, "values of r");
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  progress_bar bar("threshold");
  const std::vector<proven_threshold> results = naming_r(
      o.r, static_cast<std::int64_t>(whole.size()),
      [&](std::int64_t i) { return grid[static_cast<std::size_t>(i)].estimate(); },
      [&] {
        return proven_kappa_hat_sweep(grid, digits, o.max_digits, sweep_workers_for(o.threads),
                                      [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
      });
  bar.finish();
  std::string text = "r,kappa_hat,digits,below,above,evaluations,proven\n";
  std::vector<double> rs, ks;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const proven_threshold& t = results[i];
    const precision_scope<ball> scope(static_cast<unsigned>(t.digits));
    const std::string below = bracket_end_text(t.below, digits), above = bracket_end_text(t.above, digits);
    const auto [prefix, shared] = common_decimal_prefix(below, above);
    const std::string r = decimal_parameter_text(grid[i]);
    text += fmt::format("{},{},{},{},{},{},{}\n", r, prefix, shared, below, above, t.evaluations, t.proven ? 1 : 0);
    rs.push_back(grid[i].estimate());
    ks.push_back(static_cast<double>(t.below));
  }
  if (figure_file) {
    double top = 1;
    for (double k : ks) top = std::max(top, k);
    plot::figure f("threshold κ̂(r), proven on balls: the detachment trajectory stops resting before τ_D + 1",
                   {0, 1, "r"}, {1, top + 0.1, "κ̂"});
    f.line(rs, ks, {0.1, 0.25, 0.8}, 2.0, "κ̂(r)");
    f.points(rs, ks, {0.1, 0.25, 0.8}, 2.5);
    save_figure(f, *figure_file);
  }
  std::ostream& sink = file ? file->stream() : out;
  sink << text;
  if (file) file->commit();
}

}  // namespace

void run_threshold(const threshold_options& o, std::ostream& out, const CLI::App& app) {
  const precision_choice p =
      as_runtime_mpfr(parse_precision("--precision", o.precision, {.mpfr_digits = true, .proven = true}));
  reject_if_given(app, "--max-digits", !p.proven(), ladder_limit_rule("--precision"));
  if (p.proven()) return run_proven(o, out);
  const precision_scope<mpfr_dynamic> scope(p.digits10);
  with_precision<true>(p, [&]<class Real>() {
    if constexpr (!std::is_same_v<Real, mpfr50>) run_typed<Real>(o, p.digits10, out);
  });
}

}  // namespace chatter::cli
