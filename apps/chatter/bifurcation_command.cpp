#include "bifurcation_command.hpp"

#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "build_info.hpp"
#include "chatter/analysis/brute_force.hpp"
#include "chatter/io/diagram_hdf5.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"
#include "run_team.hpp"

namespace chatter::cli {

void setup_bifurcation(CLI::App& app, bifurcation_options& o) {
  add_kappa(app, o.kappa, "Grid A:B:N of N values of kappa (>= 0) from A to B")->required();
  add_r(app, o.r)->required();
  add_count(app, "--transient", o.transient, 0, 1000000000000, "Impacts discarded first (0 to 1e12)")
      ->capture_default_str();
  add_count(app, "--record", o.record, 1, 1000000000, "Impacts recorded after the transient (1 to 1e9)")
      ->capture_default_str();
  add_count(app, "--ics", o.ics, 1, 1000000000,
            "Initial conditions per kappa (1 to 1e9): tau0 in [0, 1), w0 in [0, 5), from --seed")
      ->capture_default_str();
  add_zeno(app, o.zeno, "Accumulation points: resolve, stall (the paper's pure map) or underflow");
  add_precision(app, o.precision);
  add_threads(app, o.threads);
  add_count(app, "--seed", o.seed, 0, std::numeric_limits<std::int64_t>::max(),
            "Seed of the initial conditions (a whole number >= 0)")
      ->capture_default_str();
  add_output(app, "--out", o.out, "Write the diagram here: CSV, or HDF5 if the name ends in .h5 (large runs)");
  add_figure(app, o.plot, "Draw the diagram (flight time against kappa) as PNG or SVG");
  app.footer(
      "Writes CSV 'kappa,ic,n,flight_time,phase,w,event': for each kappa and initial condition the recorded\n"
      "impacts n = 1..record after the transient (phase = tau mod 1). An orbit that ends early (stuck under\n"
      "--zeno stall, or resting) repeats its last state with flight time 0.\n"
      "Limits, checked before any work: kappa points x ics x record at most 2e8 (memory), and\n"
      "kappa points x ics x (transient + record) at most 1e11 impacts (about an hour on two cores).");
}

void run_bifurcation(const bifurcation_options& o, std::ostream& out) {
  with_precision(parse_precision("--precision", o.precision, {}), [&]<class Real>() {
    if (o.kappa.find(':') == std::string::npos) throw error("--kappa '" + o.kappa + "': a grid A:B:N is needed here");
    brute_force_settings<Real> s{parse_value_or_grid<Real>("--kappa", o.kappa, parameters<Real>::valid_kappa,
                                                           parameters<Real>::kappa_rule, max_grid_points),
                                 parse_r<Real>(o.r)};
    s.transient = o.transient;
    s.record = o.record;
    s.initial_conditions = o.ics;
    s.zeno = zeno_policy_named(o.zeno);
    s.seed = static_cast<std::uint64_t>(o.seed);
    const double points =
        static_cast<double>(s.kappa.n) * static_cast<double>(s.initial_conditions) * static_cast<double>(s.record);
    if (points > 2e8) {
      throw error(
          fmt::format("{} kappa x {} initial conditions x {} records = {:.3g} points: more than the limit "
                      "of 2e8 (about 10 GB in memory)",
                      s.kappa.n, s.initial_conditions, s.record, points));
    }
    const double impacts = static_cast<double>(s.kappa.n) * static_cast<double>(s.initial_conditions) *
                           (static_cast<double>(s.transient) + static_cast<double>(s.record));
    if (impacts > max_impacts_total) {
      throw error(
          fmt::format("{} kappa x {} initial conditions x ({} + {}) impacts = {:.3g} impacts: more than the "
                      "limit of {:.0e} (hours of work; split the grid)",
                      s.kappa.n, s.initial_conditions, s.transient, s.record, impacts, max_impacts_total));
    }
    require_work_for_team(s.kappa.n, "kappa values");
    const bool hdf5 = o.out.size() > 3 && o.out.compare(o.out.size() - 3, 3, ".h5") == 0;
    std::unique_ptr<output_file> file = open_output(o.out);
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    progress_bar bar("bifurcation");
    const brute_force_diagram<Real> d = brute_force(
        s, sweep_workers_for(o.threads), [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
    if (hdf5) {
      hdf5_diagram h{{}, s.initial_conditions, s.record, {}, {}, {}, {}, {}};
      for (std::int64_t k = 0; k < s.kappa.n; ++k) h.kappa.push_back(static_cast<double>(s.kappa[k]));
      for (const diagram_point<Real>& p : d.points) {
        h.flight_time.push_back(static_cast<double>(p.flight_time));
        h.phase.push_back(static_cast<double>(p.phase));
        h.w.push_back(static_cast<double>(p.w));
        h.event.push_back(static_cast<std::int8_t>(p.what));
      }
      h.attributes = {{"chatter_version", version_line()},
                      {"command_line", invocation()},
                      {"r", o.r},
                      {"kappa_grid", o.kappa},
                      {"transient", std::to_string(s.transient)},
                      {"zeno", o.zeno},
                      {"precision", o.precision},
                      {"seed", std::to_string(s.seed)},
                      {"event_codes", "0 flight, 1 grazing, 2 stick, 3 rest, 4 escape, 5 accumulation, 6 stuck"}};
      if (!file->discarded()) write_hdf5(file->temporary_path(), h);
      file->commit();
      file.reset();
    }
    if (!hdf5) {
      std::ostream& sink = file ? file->stream() : out;
      fmt::memory_buffer buffer;
      fmt::format_to(std::back_inserter(buffer), "kappa,ic,n,flight_time,phase,w,event\n");
      for (std::int64_t k = 0; k < s.kappa.n; ++k) {
        const std::string kappa = format_real(s.kappa[k]);
        for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
          for (std::int64_t n = 0; n < s.record; ++n) {
            const diagram_point<Real>& p = d.at(k, ic, n);
            fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{},{},{}\n", kappa, ic, n + 1,
                           format_real(p.flight_time), format_real(p.phase), format_real(p.w), to_string(p.what));
          }
        }
        if (buffer.size() > (1U << 20)) {
          sink.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
          buffer.clear();
        }
      }
      sink.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    }
    if (figure_file) {
      std::vector<double> x, y;
      x.reserve(d.points.size());
      y.reserve(d.points.size());
      double top = 0;
      for (std::int64_t k = 0; k < s.kappa.n; ++k) {
        for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
          for (std::int64_t n = 0; n < s.record; ++n) {
            x.push_back(static_cast<double>(s.kappa[k]));
            y.push_back(static_cast<double>(d.at(k, ic, n).flight_time));
            top = std::max(top, y.back());
          }
        }
      }
      top = std::min(top, 12.0);
      // The axis starts below zero so that chattering (flight time ~ 0) is not hidden under it.
      const double lo = static_cast<double>(s.kappa.first), hi = static_cast<double>(s.kappa.last);
      plot::figure f(fmt::format("brute force: r = {}, {} transient impacts, {} starts, zeno = {}", o.r, s.transient,
                                 s.initial_conditions, o.zeno),
                     {lo, hi > lo ? hi : lo + 1, "κ"}, {-0.03 * (top + 0.1), top + 0.1, "flight time"});
      f.density(x, y);
      save_figure(f, *figure_file);
    }
    if (file) file->commit();
  });
}

}  // namespace chatter::cli
