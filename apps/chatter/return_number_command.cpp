#include "return_number_command.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "chatter/analysis/proven_return_number.hpp"
#include "chatter/analysis/return_number.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"
#include "run_team.hpp"

namespace chatter::cli {

void setup_return_number(CLI::App& app, return_number_options& o) {
  add_r(app, o.r)->required();
  add_kappa(app, o.kappa, "One kappa (> 1) or a grid A:B:N of them (N at most 1e6)")->required();
  add_count(app, "--max-impacts", o.max_impacts, 0, 1000000000,
            "R_max: larger return numbers count as no return (0 to 1e9). The LOW orbit is kept for the comparison: "
            "threads x R_max x its state's bytes (16 for double) must stay within 2 GiB")
      ->capture_default_str();
  add_text(app, "--precision", o.precision,
           "LOW,HIGH: the orbit in LOW (double, long-double, quad), checked against HIGH (long-double, quad, "
           "mpfr50 or mpfr:D with D digits) with more bits; or auto: proven on balls")
      ->check(CLI::Validator(
          [](std::string& text) {
            if (text == "auto") return std::string();
            try {
              parse_precision_pair("--precision", text);
              return std::string();
            } catch (const error& e) {
              return std::string(e.what()).substr(std::string("--precision ").size());
            }
          },
          "LOW,HIGH|auto"))
      ->capture_default_str();
  add_max_digits(app, o.max_digits);
  add_threads(app, o.threads);
  add_part(app, o.part, "kappa grid");
  add_output(app, "--out", o.out, "Write the CSV here instead of standard output");
  add_figure(app, o.plot, "Draw log10(1 + R) against kappa (the paper's Fig. 12) as PNG or SVG");
  app.footer(
      "R is the number of impacts of the trajectory from the detachment point (tau_D, 0) before its first impact\n"
      "in the invariant chattering region (the first state whose orbit comes to rest by its next detachment\n"
      "instant). Writes CSV 'kappa,R,status,converged,tau_inf,period,R_high,status_high,agreed':\n"
      "  R, status     the LOW precision's R and outcome: returned, no-return (R > R_max) or undecided\n"
      "  converged     1 iff the HIGH orbit agrees with the LOW one within sqrt(eps_LOW) (tau in periods, w) at\n"
      "                every impact up to the return and reaches the same R and tau_inf (or also no return)\n"
      "  tau_inf       the accumulation point where the ball comes to rest (the orbit starts at tau_D in [0, 1))\n"
      "  period        excitation periods of the resulting periodic motion with repeated chattering\n"
      "  R_high, status_high   the HIGH orbit's own outcome; 'stopped' where it parted from the LOW one\n"
      "  agreed        impacts on which the two orbits agree\n"
      "A summary (the converged fraction) goes to standard error.\n"
      "\n"
      "--precision auto proves R on balls (Arb): kappa and r are the decimals as typed, enclosed at each working\n"
      "precision, never rounded through double; the grid points of A:B:N are A + i (B - A) / (N - 1) at that\n"
      "precision. Every decision up to the answer (each flight's first root, each accumulation point, the\n"
      "chattering region's test) is made on enclosures; a run that cannot decide one is repeated with more digits\n"
      "(twice, or what its loss of digits per impact says R_max impacts need), from an estimate made by a double\n"
      "run, up to --max-digits. Writes CSV\n"
      "'kappa,R,status,proven,digits,tau_inf,tau_inf_radius,period,impacts,reason':\n"
      "  status        returned, no-return (R > R_max, proven) or undecided\n"
      "  proven        1 iff the status was decided with every step on balls (agreement of two precisions never\n"
      "                sets it)\n"
      "  digits        working decimal digits of the deciding run (of the last one tried if undecided)\n"
      "  tau_inf       the accumulation point, every digit shown proven (to 1 unit in the last), and its radius\n"
      "  impacts       explicit impacts of the deciding run; reason: why the last run was undecided");
}

namespace {

// Fig. 12's drawing: log10(1 + R) against kappa, trusted values (converged or proven) apart from
// doubtful ones, no-returns along the top and undecided values along the bottom.
struct return_number_points {
  std::vector<double> trusted_k, trusted_y, doubtful_k, doubtful_y, none_k, none_y, undecided_k, undecided_y;

  void returned(double kappa, std::int64_t R, bool trusted) {
    (trusted ? trusted_k : doubtful_k).push_back(kappa);
    (trusted ? trusted_y : doubtful_y).push_back(std::log10(1.0 + static_cast<double>(R)));
  }
  void no_return(double kappa) { none_k.push_back(kappa); }
  void undecided(double kappa) { undecided_k.push_back(kappa); }

  void draw(output_file& file, const std::string& title, double lo, double hi, std::int64_t max_impacts,
            const char* trusted_label, const char* doubtful_label, const char* none_label) {
    const double top = std::log10(1.0 + static_cast<double>(max_impacts));
    none_y.assign(none_k.size(), top + 0.25);
    undecided_y.assign(undecided_k.size(), -0.1);
    plot::figure f(title, {lo, hi > lo ? hi : lo + 0.01, "κ"}, {-0.3, top + 0.5, "log10(1 + R)"});
    f.points(doubtful_k, doubtful_y, {0.95, 0.55, 0.15}, 1.6, doubtful_label);
    f.points(trusted_k, trusted_y, {0.1, 0.25, 0.8}, 2.2, trusted_label);
    f.points(none_k, none_y, {0.8, 0.1, 0.1}, 1.6, none_label);
    if (!undecided_k.empty()) f.points(undecided_k, undecided_y, {0.95, 0.55, 0.15}, 1.8, "undecided");
    save_figure(f, file);
  }
};

// Grid points times R_max, the impacts the run may have to take, against the limit stated in --help.
void check_work(const return_number_options& o, std::int64_t points, double limit) {
  const double impacts = static_cast<double>(points) * static_cast<double>(o.max_impacts + 1);
  if (impacts > limit) {
    throw error(
        fmt::format("--kappa '{}' with --max-impacts {}: {} points x {} impacts = {:.3g}, more than the limit "
                    "of {:.0e} for --precision {}",
                    o.kappa, o.max_impacts, points, o.max_impacts + 1, impacts, limit, o.precision));
  }
}

template <real_number Low>
void check_memory(const return_number_options& o, std::int64_t points, unsigned threads) {
  const double orbits = static_cast<double>(std::min<std::int64_t>(points, threads));
  const double bytes = return_number_kept_bytes<Low>(points, threads, o.max_impacts);
  if (bytes > max_kept_orbit_bytes) {
    throw error(
        fmt::format("--max-impacts {}: {:.0f} {} of up to {} impacts at {} bytes each, kept at once, need {:.3g} GiB, "
                    "more than 2 GiB (fewer --threads or a smaller R_max)",
                    o.max_impacts, orbits, orbits == 1 ? "orbit" : "orbits", o.max_impacts + 1,
                    sizeof(impact_state<Low>), bytes / (1 << 30)));
  }
}

template <real_number Low, real_number High>
void run_pair(const return_number_options& o, unsigned high_digits, std::ostream& out) {
  const Low r = parse_r<Low>(o.r);
  const linear_grid<Low> grid = parse_value_or_grid<Low>(
      "--kappa", o.kappa, [](const Low& k) { return k > Low(1) && is_finite(k); }, lift_off_rule, max_decimal_grid);
  check_work(o, grid.n, max_impacts_total);
  const sweep_part part = parse_part(o.part, grid.n, "kappa values");
  reject_plot_of_part(o.plot, part);
  const std::vector<Low> kappas = part_of(grid.points(), part);
  const auto count = static_cast<std::int64_t>(kappas.size());
  require_work_for_team(count, "kappa values");
  const unsigned threads = thread_count(o.threads);
  check_memory<Low>(o, count, threads);
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  progress_bar bar("return-number");
  // One kappa: progress within its orbits; a grid: kappa by kappa.
  const std::vector<return_number_result<Low>> results =
      grid.n == 1 ? std::vector<return_number_result<Low>>{[&] {
        const precision_scope<High> scope(high_digits);
        const return_number_result<Low> one = return_number<Low, High>(
            grid.first, r, zeno_policy::resolve, o.max_impacts, [&](double f) { bar.update_fraction(f); });
        bar.update_fraction(1);
        return one;
      }()}
                  : return_number_sweep<Low, High>(
                        kappas, r, zeno_policy::resolve, o.max_impacts, high_digits, sweep_workers_for(o.threads),
                        [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
  bar.finish();

  fmt::memory_buffer text;
  fmt::format_to(std::back_inserter(text), "kappa,R,status,converged,tau_inf,period,R_high,status_high,agreed\n");
  std::int64_t converged = 0, no_return = 0, returned = 0;
  for (const return_number_result<Low>& x : results) {
    const bool ret = x.low.status == return_status::returned;
    const bool high_ret = x.high.status == return_status::returned;
    const bool stopped = x.low.status != return_status::undecided && !x.converged && x.high.impacts == 0;
    fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{},{},{},{}\n", format_real(x.kappa),
                   ret ? std::to_string(x.low.R) : "", to_string(x.low.status), x.converged ? 1 : 0,
                   ret ? format_real(x.low.tau_inf) : "", ret ? std::to_string(x.low.period) : "",
                   high_ret ? std::to_string(x.high.R) : "", stopped ? "stopped" : to_string(x.high.status), x.agreed);
    converged += x.converged;
    no_return += x.low.status == return_status::no_return;
    returned += ret;
  }
  if (figure_file) {
    return_number_points points;
    for (const return_number_result<Low>& x : results) {
      const double k = static_cast<double>(x.kappa);
      if (x.low.status == return_status::returned) {
        points.returned(k, x.low.R, x.converged);
      } else {
        points.no_return(k);
      }
    }
    const auto [low_name, high_name] = [&] {
      const auto comma = o.precision.find(',');
      return std::pair{o.precision.substr(0, comma), o.precision.substr(comma + 1)};
    }();
    points.draw(*figure_file,
                fmt::format("return number R, r = {}, R_max = {}: {} of {} converged ({} against {})", o.r,
                            o.max_impacts, converged, results.size(), low_name, high_name),
                static_cast<double>(grid.first), static_cast<double>(grid.last), o.max_impacts, "converged",
                "not converged", "no return");
  }
  std::ostream& sink = file ? file->stream() : out;
  sink.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (file) file->commit();
  const double n = static_cast<double>(results.size());
  std::cerr << fmt::format(
      "return-number: {} kappa values, {} returned within R_max = {}, {} no return; converged in {}: {} ({:.1f}%)\n",
      results.size(), returned, o.max_impacts, no_return, o.precision, converged,
      100.0 * static_cast<double>(converged) / n);
}

void run_proven(const return_number_options& o, std::ostream& out) {
  const decimal_parameter r = parse_decimal_value("--r", o.r, valid_r_enclosure, parameters<double>::r_rule);
  const std::vector<decimal_parameter> whole =
      parse_decimal_values("--kappa", o.kappa, true, lifts_off_enclosure, lift_off_rule);
  const sweep_part part = parse_part(o.part, static_cast<std::int64_t>(whole.size()), "kappa values");
  reject_plot_of_part(o.plot, part);
  const std::vector<decimal_parameter> kappa = part_of(whole, part);
  check_work(o, static_cast<std::int64_t>(kappa.size()), max_proven_impacts);
  require_work_for_team(static_cast<std::int64_t>(kappa.size()), "kappa values");
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  progress_bar bar("return-number");
  const std::vector<proven_return> results = proven_return_number_sweep(
      kappa, r, o.max_impacts, precision_ladder{o.max_digits, 0}, sweep_workers_for(o.threads),
      [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
  bar.finish();
  fmt::memory_buffer text;
  fmt::format_to(std::back_inserter(text),
                 "kappa,R,status,proven,digits,tau_inf,tau_inf_radius,period,impacts,reason\n");
  std::int64_t proven = 0, returned = 0, no_return = 0;
  int most_digits = 0;
  return_number_points points;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const proven_return& x = results[i];
    const bool ret = x.proven && x.status == return_status::returned;
    const std::string k = decimal_parameter_text(kappa[i]);
    std::string reason = x.reason;
    for (char& c : reason)
      if (c == ',') c = ';';
    fmt::format_to(std::back_inserter(text), "{},{},{},{},{},{},{},{},{},{}\n", k, ret ? std::to_string(x.R) : "",
                   to_string(x.status), x.proven ? 1 : 0, x.digits, ret ? proven_value_text(x.tau_inf) : "",
                   ret ? radius_text(x.tau_inf) : "", ret ? std::to_string(x.period) : "", x.impacts, reason);
    proven += x.proven;
    returned += ret;
    no_return += x.proven && x.status == return_status::no_return;
    most_digits = std::max(most_digits, x.digits);
    const double kd = kappa[i].estimate();
    if (ret) {
      points.returned(kd, x.R, true);
    } else if (x.proven) {
      points.no_return(kd);
    } else {
      points.undecided(kd);
    }
  }
  if (figure_file) {
    points.draw(*figure_file,
                fmt::format("proven return number R, r = {}, R_max = {}: {} of {} proven", o.r, o.max_impacts, proven,
                            results.size()),
                kappa.front().estimate(), kappa.back().estimate(), o.max_impacts, "proven R", "", "proven no return");
  }
  std::ostream& sink = file ? file->stream() : out;
  sink.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (file) file->commit();
  const double n = static_cast<double>(results.size());
  std::cerr << fmt::format(
      "return-number: {} kappa values, {} proven ({:.1f}%): {} returned, {} no return within R_max = {}; {} undecided; "
      "up to {} digits\n",
      results.size(), proven, 100.0 * static_cast<double>(proven) / n, returned, no_return, o.max_impacts,
      results.size() - static_cast<std::size_t>(proven), most_digits);
}

}  // namespace

void run_return_number(const return_number_options& o, std::ostream& out, const CLI::App& app) {
  reject_if_given(app, "--max-digits", o.precision != "auto", ladder_limit_rule("--precision"));
  if (o.precision == "auto") return run_proven(o, out);
  const auto pair = parse_precision_pair("--precision", o.precision);
  const precision_choice& low = pair.first;
  const precision_choice& high = pair.second;  // not a structured binding: lambdas capture it (clang 14)
  const precision_scope<mpfr_dynamic> scope(high.name == "mpfr" ? high.digits10 : 50U);
  with_precision<true>(low, [&]<class Low>() {
    with_precision<true>(high, [&]<class High>() {
      if constexpr (!std::is_same_v<Low, mpfr_dynamic> && !std::is_same_v<Low, mpfr50> &&
                    !std::is_same_v<High, mpfr50> && !std::is_same_v<High, double> &&
                    (runtime_precision<High>::value ||
                     std::numeric_limits<High>::digits > std::numeric_limits<Low>::digits)) {
        run_pair<Low, High>(o, high.digits10, out);
      } else {
        throw error("--precision '" + o.precision + "': HIGH must have more bits than LOW");
      }
    });
  });
}

}  // namespace chatter::cli
