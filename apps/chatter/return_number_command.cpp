#include "return_number_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <ostream>

#include "chatter/analysis/return_number.hpp"
#include "chatter/plot/figure.hpp"
#include "cli_support.hpp"
#include "output_file.hpp"
#include "progress.hpp"
#include "run_time_precision.hpp"

namespace chatter::cli {

void setup_return_number(CLI::App& app, return_number_options& o) {
  app.add_option("--r", o.r, "Restitution coefficient, 0 < r < 1")->required();
  app.add_option("--kappa", o.kappa, "One kappa (> 1) or a grid A:B:N of them")->required();
  app.add_option("--max-impacts", o.max_impacts, "R_max: larger return numbers count as no return (0 to 1e9)")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1000000000}))
      ->capture_default_str();
  app.add_option("--precision", o.precision,
                 "LOW,HIGH: the orbit in LOW (double, long-double, quad), checked against HIGH (long-double, quad, "
                 "mpfr50 or mpfr:D with D digits) with more bits")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "Threads (default: all cores); the result does not depend on it")
      ->check(CLI::Range(0, 1024));
  app.add_option("--out", o.out, "Write the CSV here instead of standard output");
  app.add_option("--plot", o.plot, "Draw log10(1 + R) against kappa (the paper's Fig. 12) as PNG or SVG");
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
      "A summary (the converged fraction) goes to standard error.");
}

namespace {

template <real_number Low, real_number High>
void run_pair(const return_number_options& o, unsigned high_digits, std::ostream& out) {
  const Low r = parse_r<Low>(o.r);
  linear_grid<Low> grid{Low(0), Low(0), 1};
  if (o.kappa.find(':') != std::string::npos) {
    grid = parse_option_grid<Low>(o.kappa);
  } else {
    const Low kappa = parse_kappa<Low>(o.kappa);
    grid = {kappa, kappa, 1};
  }
  if (!(grid.first > Low(1))) {
    throw error("--kappa '" + o.kappa + "': every kappa must be > 1 (the return number needs a detachment phase)");
  }
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  progress_bar bar("return-number");
  const std::vector<return_number_result<Low>> results = return_number_sweep<Low, High>(
      grid, r, o.max_impacts, high_digits, thread_count(o.threads),
      [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });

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
    std::vector<double> xc, yc, xu, yu, xn, yn;
    const double top = std::log10(1.0 + static_cast<double>(o.max_impacts));
    for (const return_number_result<Low>& x : results) {
      const double k = static_cast<double>(x.kappa);
      if (x.low.status == return_status::returned) {
        const double y = std::log10(1.0 + static_cast<double>(x.low.R));
        (x.converged ? xc : xu).push_back(k);
        (x.converged ? yc : yu).push_back(y);
      } else {
        xn.push_back(k);
        yn.push_back(top + 0.25);
      }
    }
    const double lo = static_cast<double>(grid.first), hi = static_cast<double>(grid.last);
    const auto [low_name, high_name] = [&] {
      const auto comma = o.precision.find(',');
      return std::pair{o.precision.substr(0, comma), o.precision.substr(comma + 1)};
    }();
    plot::figure f(fmt::format("return number R, r = {}, R_max = {}: {} of {} converged ({} against {})", o.r,
                               o.max_impacts, converged, results.size(), low_name, high_name),
                   {lo, hi > lo ? hi : lo + 0.01, "κ"}, {-0.2, top + 0.5, "log10(1 + R)"});
    f.points(xu, yu, {0.95, 0.55, 0.15}, 1.6, "not converged");
    f.points(xc, yc, {0.1, 0.25, 0.8}, 2.2, "converged");
    f.points(xn, yn, {0.8, 0.1, 0.1}, 1.6, "no return");
    save_figure(f, *figure_file);
  }
  std::ostream& sink = file ? file->stream() : out;
  sink.write(text.data(), static_cast<std::streamsize>(text.size()));
  if (file) file->commit();
  const double n = static_cast<double>(results.size());
  std::cerr << fmt::format(
      "return-number: {} kappa values, {} returned within R_max = {}, {} no return; converged in {}: {} ({:.1f}%)\n",
      results.size(), returned, o.max_impacts, no_return, o.precision, converged, 100.0 * static_cast<double>(converged) / n);
}

}  // namespace

void run_return_number(const return_number_options& o, std::ostream& out) {
  const auto comma = o.precision.find(',');
  if (comma == std::string::npos) {
    throw error("--precision '" + o.precision + "': give two precisions LOW,HIGH, for example double,quad");
  }
  const precision_choice low = parse_precision_choice("--precision", o.precision.substr(0, comma));
  const precision_choice high = parse_precision_choice("--precision", o.precision.substr(comma + 1));
  if (low.name == "mpfr") {
    throw error("--precision '" + o.precision + "': LOW must be double, long-double or quad");
  }
  if (high.name == "double" || precision_choice_bits(high) <= precision_choice_bits(low)) {
    throw error("--precision '" + o.precision + "': HIGH must have more bits than LOW");
  }
  const precision_scope<mpfr_dynamic> scope(high.digits10);
  with_precision_choice(low, [&]<class Low>() {
    with_precision_choice(high, [&]<class High>() {
      if constexpr (!std::is_same_v<Low, mpfr_dynamic> && !std::is_same_v<High, double> &&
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
