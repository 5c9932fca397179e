#include "bifurcation_command.hpp"

#include <iostream>
#include <limits>
#include <memory>
#include <ostream>
#include <span>

#include <fmt/format.h>

#include "build_info.hpp"
#include "chatter/analysis/brute_force.hpp"
#include "chatter/analysis/proven_brute_force.hpp"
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
  add_precision(app, o.precision, {.proven = true});
  add_max_digits(app, o.max_digits);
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
      "kappa points x ics x (transient + record) at most 1e11 impacts (about an hour on two cores).\n"
      "\n"
      "--precision auto proves each trajectory on balls (Arb), under --zeno resolve or stall: kappa and r are\n"
      "the decimals as typed, enclosed at each working precision (the grid points of A:B:N are\n"
      "A + i (B - A) / (N - 1) at that precision); the initial conditions are the double diagram's (exact).\n"
      "A trajectory is proven when every step of its transient and record is decided on enclosures and every\n"
      "recorded flight time, phase and w is enclosed within 1e-10; otherwise it is repeated with more digits\n"
      "(from 30 + 0.1 per impact, then twice as many or what its loss of digits per impact says the impacts\n"
      "need) up to --max-digits, and still failing it is undecided. Beside it the same trajectory of the double\n"
      "diagram (what --precision double writes) is computed and compared. Writes CSV\n"
      "'kappa,ic,n,flight_time,phase,w,event,proven,digits,radius,double_flight_time,double_agrees,reason':\n"
      "  flight_time, phase, w   proven: only the digits the enclosure guarantees (to 1 unit in the last, at\n"
      "                most 25); undecided: empty (and event 'undecided')\n"
      "  proven        1 iff the trajectory is proven; digits: working decimal digits of the deciding run (of\n"
      "                the last one tried if undecided)\n"
      "  radius        the largest radius of the row's three enclosures (at most 1e-10 where proven)\n"
      "  double_flight_time   the double diagram's flight time of this impact\n"
      "  double_agrees 1 iff the trajectory is proven and every recorded double flight time is within 1e-6 of\n"
      "                the proven one; reason: why the trajectory is undecided, and at which impact\n"
      "A summary goes to standard error: of the double diagram's scattered trajectories (the dark region, as\n"
      "chatter classify counts it: period > 5 or none, within 1e-6), how many it shows right (proven, and the\n"
      "double values agree: dynamics), wrong (proven, they do not: rounding) and how many are undecided.\n"
      "Limits with auto, checked before any work: --transient at most 1e5, kappa points x ics x record at most\n"
      "1e7, and kappa points x ics x (transient + record) at most 5e7 impacts per worker (threads x MPI\n"
      "processes): on balls an impact costs 40 us to 2 ms, so that is up to a day of work for each.");
}

namespace {

void require_grid(const bifurcation_options& o) {
  if (o.kappa.find(':') == std::string::npos) throw error("--kappa '" + o.kappa + "': a grid A:B:N is needed here");
}

// The sizes of a run against its limits: points kept in memory, impacts of work (the limit's
// text says what it is and why).
void check_size(std::int64_t kappas, const bifurcation_options& o, double max_points, const char* points_text,
                double max_impacts, const std::string& limit_text) {
  const double points = static_cast<double>(kappas) * static_cast<double>(o.ics) * static_cast<double>(o.record);
  if (points > max_points) {
    throw error(
        fmt::format("{} kappa x {} initial conditions x {} records = {:.3g} points: more than the limit "
                    "of {}",
                    kappas, o.ics, o.record, points, points_text));
  }
  const double impacts = static_cast<double>(kappas) * static_cast<double>(o.ics) *
                         (static_cast<double>(o.transient) + static_cast<double>(o.record));
  if (impacts > max_impacts) {
    throw error(
        fmt::format("{} kappa x {} initial conditions x ({} + {}) impacts = {:.3g} impacts: more than the "
                    "limit of {}",
                    kappas, o.ics, o.transient, o.record, impacts, limit_text));
  }
}

template <real_number Real>
brute_force_settings<Real> double_settings(const bifurcation_options& o) {
  brute_force_settings<Real> s{parse_value_or_grid<Real>("--kappa", o.kappa, parameters<Real>::valid_kappa,
                                                         parameters<Real>::kappa_rule, max_grid_points),
                               parse_r<Real>(o.r)};
  s.transient = o.transient;
  s.record = o.record;
  s.initial_conditions = o.ics;
  s.zeno = zeno_policy_named(o.zeno);
  s.seed = static_cast<std::uint64_t>(o.seed);
  return s;
}

bool names_hdf5(const std::string& path) { return path.size() > 3 && path.compare(path.size() - 3, 3, ".h5") == 0; }

std::vector<std::pair<std::string, std::string>> hdf5_attributes(const bifurcation_options& o) {
  return {{"chatter_version", version_line()},
          {"command_line", invocation()},
          {"r", o.r},
          {"kappa_grid", o.kappa},
          {"transient", std::to_string(o.transient)},
          {"zeno", o.zeno},
          {"precision", o.precision},
          {"seed", std::to_string(o.seed)},
          {"event_codes", "0 flight, 1 grazing, 2 stick, 3 rest, 4 escape, 5 accumulation, 6 stuck"}};
}

// The flight-time axis of both diagrams: from below zero, so that chattering (flight time ~ 0) is
// not hidden under the axis, to the highest flight time (at most 12).
plot::axis flight_time_axis(double top) {
  top = std::min(top, 12.0);
  return {-0.03 * (top + 0.1), top + 0.1, "flight time"};
}

void run_double(const bifurcation_options& o, std::ostream& out) {
  with_precision(parse_precision("--precision", o.precision, {}), [&]<class Real>() {
    require_grid(o);
    const brute_force_settings<Real> s = double_settings<Real>(o);
    check_size(s.kappa.n, o, 2e8, "2e8 (about 10 GB in memory)", max_impacts_total,
               fmt::format("{:.0e} (hours of work; split the grid)", max_impacts_total));
    require_work_for_team(s.kappa.n, "kappa values");
    const bool hdf5 = names_hdf5(o.out);
    std::unique_ptr<output_file> file = open_output(o.out);
    std::unique_ptr<output_file> figure_file = open_figure(o.plot);
    progress_bar bar("bifurcation");
    const brute_force_diagram<Real> d = brute_force(
        s, sweep_workers_for(o.threads), [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
    if (hdf5) {
      hdf5_diagram h{{}, s.initial_conditions, s.record, {}, {}, {}, {}, {}, {}};
      for (std::int64_t k = 0; k < s.kappa.n; ++k) h.kappa.push_back(static_cast<double>(s.kappa[k]));
      for (const diagram_point<Real>& p : d.points) {
        h.flight_time.push_back(static_cast<double>(p.flight_time));
        h.phase.push_back(static_cast<double>(p.phase));
        h.w.push_back(static_cast<double>(p.w));
        h.event.push_back(static_cast<std::int8_t>(p.what));
      }
      h.attributes = hdf5_attributes(o);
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
      const double lo = static_cast<double>(s.kappa.first), hi = static_cast<double>(s.kappa.last);
      plot::figure f(fmt::format("brute force: r = {}, {} transient impacts, {} starts, zeno = {}", o.r, s.transient,
                                 s.initial_conditions, o.zeno),
                     {lo, hi > lo ? hi : lo + 1, "κ"}, flight_time_axis(top));
      f.density(x, y);
      save_figure(f, *figure_file);
    }
    if (file) file->commit();
  });
}

// The enclosure of a point with the largest radius (radii are exact points: certain comparisons).
const ball& widest(const diagram_point<ball>& p) {
  const ball* out = &p.flight_time;
  for (const ball* x : {&p.phase, &p.w}) {
    if (radius(*x) > radius(*out)) out = x;
  }
  return *out;
}

std::string csv_text(std::string s) {
  for (char& c : s) {
    if (c == ',') c = ';';
  }
  return s;
}

// A proven diagram beside the double one of the same grid and starts.
struct proven_diagram {
  const proven_brute_force_settings& s;
  const std::vector<proven_trajectory>& proven;
  const brute_force_diagram<double>& plain;

  std::int64_t kappas() const { return static_cast<std::int64_t>(s.kappa.size()); }
  const proven_trajectory& trajectory(std::int64_t k, std::int64_t ic) const {
    return proven[static_cast<std::size_t>(k * s.initial_conditions + ic)];
  }
  std::span<const diagram_point<double>> plain_record(std::int64_t k, std::int64_t ic) const {
    return {&plain.at(k, ic, 0), static_cast<std::size_t>(s.record)};
  }
};

void write_proven_hdf5(const proven_diagram& d, const bifurcation_options& o, output_file& file) {
  const proven_brute_force_settings& s = d.s;
  hdf5_diagram h{{}, s.initial_conditions, s.record, {}, {}, {}, {}, hdf5_attributes(o), {}};
  const double none = std::numeric_limits<double>::quiet_NaN();
  for (std::int64_t k = 0; k < d.kappas(); ++k) {
    h.kappa.push_back(s.kappa[static_cast<std::size_t>(k)].estimate());
    for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
      const proven_trajectory& t = d.trajectory(k, ic);
      h.proven.push_back(t.proven ? 1 : 0);
      for (std::int64_t n = 0; n < s.record; ++n) {
        const diagram_point<ball>* p = t.proven ? &t.points[static_cast<std::size_t>(n)] : nullptr;
        h.flight_time.push_back(p ? static_cast<double>(p->flight_time) : none);
        h.phase.push_back(p ? static_cast<double>(p->phase) : none);
        h.w.push_back(p ? static_cast<double>(p->w) : none);
        h.event.push_back(static_cast<std::int8_t>(p ? p->what : event::undecided));
      }
    }
  }
  if (!file.discarded()) write_hdf5(file.temporary_path(), h);
}

void write_proven_csv(const proven_diagram& d, double tolerance, std::ostream& sink) {
  const proven_brute_force_settings& s = d.s;
  fmt::memory_buffer buffer;
  fmt::format_to(std::back_inserter(buffer),
                 "kappa,ic,n,flight_time,phase,w,event,proven,digits,radius,double_flight_time,double_agrees,"
                 "reason\n");
  for (std::int64_t k = 0; k < d.kappas(); ++k) {
    const std::string kappa = decimal_parameter_text(s.kappa[static_cast<std::size_t>(k)]);
    for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
      const proven_trajectory& t = d.trajectory(k, ic);
      const int agrees = double_agrees(t, d.plain_record(k, ic), tolerance) ? 1 : 0;
      const std::string reason = csv_text(t.reason);
      for (std::int64_t n = 0; n < s.record; ++n) {
        const std::string plain_flight = format_real(d.plain.at(k, ic, n).flight_time);
        if (t.proven) {
          const diagram_point<ball>& p = t.points[static_cast<std::size_t>(n)];
          fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{},{},{},1,{},{},{},{},\n", kappa, ic, n + 1,
                         proven_value_text(p.flight_time), proven_value_text(p.phase), proven_value_text(p.w),
                         to_string(p.what), t.digits, radius_text(widest(p)), plain_flight, agrees);
        } else {
          fmt::format_to(std::back_inserter(buffer), "{},{},{},,,,undecided,0,{},,{},0,{}\n", kappa, ic, n + 1,
                         t.digits, plain_flight, reason);
        }
      }
    }
    if (buffer.size() > (1U << 20)) {
      sink.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      buffer.clear();
    }
  }
  sink.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
}

// The proven points as a density raster; the undecided trajectories' kappa in orange along the
// bottom, below the zero flight times.
void draw_proven(const proven_diagram& d, const bifurcation_options& o, const dark_region_tally& tally,
                 output_file& file) {
  std::vector<double> x, y, undecided_x;
  double top = 0;
  for (std::int64_t k = 0; k < d.kappas(); ++k) {
    const double kappa = d.s.kappa[static_cast<std::size_t>(k)].estimate();
    for (std::int64_t ic = 0; ic < d.s.initial_conditions; ++ic) {
      const proven_trajectory& t = d.trajectory(k, ic);
      if (!t.proven) undecided_x.push_back(kappa);
      for (const diagram_point<ball>& p : t.points) {
        x.push_back(kappa);
        y.push_back(static_cast<double>(p.flight_time));
        top = std::max(top, y.back());
      }
    }
  }
  const double lo = d.s.kappa.front().estimate(), hi = d.s.kappa.back().estimate();
  const plot::axis time_axis = flight_time_axis(top);
  plot::figure f(fmt::format("proven brute force: r = {}, {} transient impacts, {} starts, zeno = {}: {} of {} "
                             "trajectories proven",
                             o.r, d.s.transient, d.s.initial_conditions, o.zeno, tally.proven, tally.trajectories),
                 {lo, hi > lo ? hi : lo + 1, "κ"}, time_axis);
  f.density(x, y);
  if (!undecided_x.empty()) {
    f.points(undecided_x, std::vector<double>(undecided_x.size(), 0.6 * time_axis.lo), {0.95, 0.55, 0.15}, 1.8,
             "undecided");
  }
  save_figure(f, file);
}

std::string summary_text(const dark_region_tally& tally, int most_digits, double tolerance) {
  auto share = [](std::int64_t part, std::int64_t whole) {
    return whole == 0 ? 0.0 : 100.0 * static_cast<double>(part) / static_cast<double>(whole);
  };
  return fmt::format(
      "bifurcation: {} trajectories, {} proven ({:.1f}%), up to {} digits; the double diagram agrees within {:g} "
      "on {} ({:.1f}%); its dark (scattered) trajectories: {}, of them dynamics {} ({:.1f}%), rounding {} "
      "({:.1f}%), undecided {} ({:.1f}%); scattered in the proven diagram: {}\n",
      tally.trajectories, tally.proven, share(tally.proven, tally.trajectories), most_digits, tolerance, tally.agreeing,
      share(tally.agreeing, tally.trajectories), tally.double_dark, tally.double_dark_dynamics,
      share(tally.double_dark_dynamics, tally.double_dark), tally.double_dark_rounding,
      share(tally.double_dark_rounding, tally.double_dark), tally.double_dark_undecided,
      share(tally.double_dark_undecided, tally.double_dark), tally.proven_dark);
}

// The settings of --precision auto, each read and checked by its rule.
proven_brute_force_settings proven_settings(const bifurcation_options& o) {
  require_grid(o);
  proven_brute_force_settings s;
  s.zeno = zeno_policy_named(o.zeno);
  check_proven_orbit("--transient", o.transient, "--zeno", s.zeno, "--precision");
  s.r = parse_decimal_value("--r", o.r, valid_r_enclosure, parameters<double>::r_rule);
  s.kappa = parse_decimal_values("--kappa", o.kappa, true, valid_kappa_enclosure, parameters<double>::kappa_rule);
  s.transient = o.transient;
  s.record = o.record;
  s.initial_conditions = o.ics;
  s.seed = static_cast<std::uint64_t>(o.seed);
  s.ladder = {o.max_digits, 0};
  return s;
}

void run_proven(const bifurcation_options& o, std::ostream& out) {
  const proven_brute_force_settings s = proven_settings(o);
  const auto kappas = static_cast<std::int64_t>(s.kappa.size());
  // The double diagram of the same grid and starts, bit for bit what --precision double draws.
  const brute_force_settings<double> plain = double_settings<double>(o);
  require_work_for_team(kappas, "kappa values");
  const sweep_workers workers = sweep_workers_for(o.threads);
  const double count = static_cast<double>(workers.threads) * (workers.team ? workers.team->size() : 1);
  check_size(kappas, o, 1e7, "1e7 for --precision auto (balls in memory)", max_proven_impacts_per_worker * count,
             fmt::format("{:.0e} per worker x {:.0f} (threads x processes) for --precision auto (days of work; "
                         "split the grid, or share it among a cluster's ranks)",
                         max_proven_impacts_per_worker, count));
  std::unique_ptr<output_file> file = open_output(o.out);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  progress_bar bar("bifurcation");
  const std::vector<proven_trajectory> proven =
      proven_brute_force(s, workers, [&](std::int64_t done, std::int64_t total) { bar.update(done, total); });
  const brute_force_diagram<double> plain_diagram = brute_force(plain, workers, [](std::int64_t, std::int64_t) {});
  bar.finish();
  const proven_diagram d{s, proven, plain_diagram};
  const window_rules rules{};  // chatter classify's: 1e-6, periods up to 5
  dark_region_tally tally;
  int most_digits = 0;
  for (std::int64_t k = 0; k < kappas; ++k) {
    for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
      tally.add(d.trajectory(k, ic), d.plain_record(k, ic), rules);
      most_digits = std::max(most_digits, d.trajectory(k, ic).digits);
    }
  }
  if (names_hdf5(o.out)) {
    write_proven_hdf5(d, o, *file);
  } else {
    write_proven_csv(d, rules.tolerance, file ? file->stream() : out);
  }
  if (figure_file) draw_proven(d, o, tally, *figure_file);
  if (file) file->commit();
  std::cerr << summary_text(tally, most_digits, rules.tolerance);
}

}  // namespace

void run_bifurcation(const bifurcation_options& o, std::ostream& out, const CLI::App& app) {
  reject_if_given(app, "--max-digits", o.precision != "auto", ladder_limit_rule("--precision"));
  if (o.precision == "auto") return run_proven(o, out);
  run_double(o, out);
}

}  // namespace chatter::cli
