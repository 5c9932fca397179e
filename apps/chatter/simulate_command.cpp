#include "simulate_command.hpp"

#include <cmath>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "chatter/analysis/event_intervals.hpp"
#include "chatter/io/units_text.hpp"
#include "chatter/plot/figure.hpp"
#include "options.hpp"
#include "output_file.hpp"
#include "progress.hpp"

namespace chatter::cli {

void setup_simulate(CLI::App& app, simulate_options& o) {
  add_choice(app, "--method", o.method, {"event", "moreau"},
             "event: exact event-driven motion; moreau: Moreau's time-stepping")
      ->capture_default_str();
  add_kappa(app, o.kappa, "Acceleration ratio kappa = A Omega^2 / g (>= 0), or give --amplitude");
  add_r(app, o.r)->required();
  add_text(app, "--amplitude", o.amplitude, "Table amplitude A [m] with --g and --omega: kappa = A Omega^2 / g");
  add_text(app, "--h", o.h, "Time step of --method moreau, in excitation periods (> 0)")->capture_default_str();
  add_text(app, "--t-end", o.t_end, "Duration in excitation periods (> 0)")->required();
  add_text(app, "--t0", o.t0, "Start time (phase) in periods; the run covers [t0, t0 + t-end]")->capture_default_str();
  add_text(app, "--x0", o.x0, "Initial gap xi at t = 0 (0 to 1e12, dimensionless)")->capture_default_str();
  add_text(app, "--v0", o.v0, "Initial relative velocity w at t = 0 (-1e6 to 1e6, dimensionless)")
      ->capture_default_str();
  add_zeno(app, o.zeno, "Accumulation points of --method event: resolve, stall or underflow");
  add_count(app, "--samples", o.samples, 1, 100000000, "Samples of the time series (1 to 1e8)")->capture_default_str();
  add_output(app, "--out", o.out, "Write the time series here (CSV) instead of to standard output");
  add_output(app, "--impacts", o.impacts, "Write the impacts, accumulations and contact phases here (CSV)");
  CLI::Option* plot = add_figure(app, o.plot, "Draw ball and table against time as PNG or SVG");
  app.add_flag("--plot-gap", o.plot_gap, "With --plot: draw the gap xi instead of ball and table")->needs(plot);
  CLI::Option* summary =
      app.add_flag("--summary", o.summary, "Write one line of counts to standard output and nothing else");
  app.add_flag("--intervals", o.intervals,
               "Write the times between successive accumulation points (event) or contact phases (moreau) instead")
      ->excludes(summary);
  add_text(app, "--g", o.g, "Gravity [m/s^2]: adds dimensional columns (needs --omega)");
  add_text(app, "--omega", o.omega, "Excitation frequency Omega [rad/s] (needs --g)");
  app.footer(
      "Time series columns: t (periods), gap xi, velocity w, table, ball (ball = gap + table), dimensionless;\n"
      "with --g and --omega also t_s, gap_m, velocity_m_s, table_m, ball_m (A = kappa g / Omega^2).\n"
      "Impacts columns: n, tau (impact phase, absolute), w (post-impact velocity), event, detail (tail impacts of\n"
      "an accumulation; steps of a Moreau contact phase). Output files appear only when complete.\n"
      "--intervals writes CSV 'events,distinct_intervals,intervals': the accumulation points (event) or contact\n"
      "phases (moreau) of the run, how many different intervals between successive ones there are, each rounded\n"
      "to 0.1 period, and each such interval with its count, 'Dxc' for c times D periods, space-separated in\n"
      "increasing D.");
}

namespace {

double positive(std::string_view option, const std::string& text) {
  return parse_checked<double>(option, text, is_positive, positive_rule);
}

// The options' units as the library reads them.
unit_text units_given(const simulate_options& o) { return {o.kappa, o.amplitude, o.g, o.omega}; }

struct result {
  std::vector<double> t, ball, table;  // for the figure
  std::string series;
  std::string impacts = "n,tau,w,event,detail\n";
  std::string summary;
  std::vector<double> event_times;  // accumulation points (event), starts of contact phases (moreau)
};

void write_header(std::string& text, const si_scales& u) {
  text += "t,gap,velocity,table,ball";
  if (u.dimensional) text += ",t_s,gap_m,velocity_m_s,table_m,ball_m";
  text += '\n';
}

void write_sample(result& r, const si_scales& u, double t, double gap, double velocity, double table) {
  r.t.push_back(t);
  r.ball.push_back(gap + table);
  r.table.push_back(table);
  std::string& text = r.series;
  text += fmt::format("{},{},{},{},{}", format_real(t), format_real(gap), format_real(velocity), format_real(table),
                      format_real(gap + table));
  if (u.dimensional) {
    text += fmt::format(",{},{},{},{},{}", format_real(t * u.time), format_real(gap * u.length),
                        format_real(velocity * u.velocity), format_real(table * u.length),
                        format_real((gap + table) * u.length));
  }
  text += '\n';
}

result simulate_event(const simulate_options& o, const parameters<double>& p, double t0, double t_end, double x0,
                      double v0, const si_scales& u) {
  result out;
  const zeno_map<double> z{impact_map<double>{p}, zeno_policy_named(o.zeno)};
  motion<double> m{p};
  std::int64_t n = 0;
  const bool keep_impacts = !o.impacts.empty();  // the table takes three times the motion's memory
  progress_bar bar("simulate");
  const simulation_counts<double> c =
      simulate_events(m, z, t0, x0, v0, t0 + t_end, [&](const impact_state<double>&, const step_result<double>& s) {
        ++n;
        if ((n & 0xFFF) == 0) bar.update(std::llround(1000 * (s.state.tau - t0) / t_end), 1000);
        if (keep_impacts) {
          out.impacts += fmt::format("{},{},{},{},{}\n", n, format_real(s.state.tau), format_real(s.state.w),
                                     to_string(s.what), s.tail_impacts);
        }
        if (s.what == event::accumulation) out.event_times.push_back(s.state.tau);
      });
  write_header(out.series, u);
  for (const motion_sample<double>& s : m.sample(o.samples, t0 + t_end)) {
    write_sample(out, u, s.t, s.gap, s.velocity, s.table);
  }
  out.summary = fmt::format("steps={} impacts={} contact_phases={} accumulations={} last={}\n", n, c.impacts,
                            c.contact_phases, c.accumulations, to_string(c.last));
  return out;
}

result simulate_moreau(const simulate_options& o, const parameters<double>& p, double t0, double t_end, double x0,
                       double v0, const si_scales& u) {
  result out;
  const double h = positive("--h", o.h);
  const double steps_wanted = std::ceil(t_end / h);
  if (steps_wanted > 1e11) {
    throw error("--t-end / --h = " + format_real(steps_wanted) + " steps: more than the limit of 1e11");
  }
  const auto steps = static_cast<std::int64_t>(steps_wanted);
  const moreau_scheme<double> scheme(p, h, t0);
  moreau_bookkeeping<double> book;
  const std::int64_t stride = std::max<std::int64_t>(1, steps / o.samples);
  write_header(out.series, u);
  write_sample(out, u, t0, x0, v0, table_position(p.kappa(), t0));
  std::int64_t row = 0;
  std::int64_t contact_start = 0;
  std::int64_t previous_run = 0;
  progress_bar bar("simulate");
  scheme.run({0, x0, v0}, steps, [&](const moreau_state<double>& s) {
    if ((s.k & 0xFFFFF) == 0) bar.update(s.k, steps);
    const bool impact = book.record(s);
    if (impact) {
      out.impacts += fmt::format("{},{},{},impact,1\n", ++row, format_real(scheme.time(s.k)), format_real(s.velocity));
      contact_start = s.k;
    }
    if (book.run == 0 && previous_run >= 2) {
      out.impacts += fmt::format("{},{},0,contact,{}\n", ++row, format_real(scheme.time(contact_start)), previous_run);
      out.event_times.push_back(scheme.time(contact_start));
    }
    previous_run = book.run;
    if (s.k % stride == 0) {
      const double t = scheme.time(s.k);
      write_sample(out, u, t, s.gap, s.velocity, table_position(p.kappa(), t));
    }
  });
  if (book.run >= 2) {  // a contact phase still going at the end
    out.impacts += fmt::format("{},{},0,contact,{}\n", ++row, format_real(scheme.time(contact_start)), book.run);
    out.event_times.push_back(scheme.time(contact_start));
  }
  out.summary = fmt::format("steps={} impacts={} contact_phases={}\n", steps, book.impacts, book.contact_phases);
  return out;
}

}  // namespace

void run_simulate(const simulate_options& o, std::ostream& out, const CLI::App& app) {
  const bool moreau = o.method == "moreau";
  reject_if_given(app, "--zeno", moreau, "accumulation points are resolved by --method event only");
  reject_if_given(app, "--h", !moreau, "the time step belongs to --method moreau; --method event has no step");
  const parameters<double> p = parse_parameters<double>(kappa_text(units_given(o), argument_style::option), o.r);
  const double t_end = positive("--t-end", o.t_end);
  // Beyond these a flight spans more than 1e6 periods, where double cannot resolve the phase.
  const double x0 = parse_checked<double>(
      "--x0", o.x0, [&](double x) { return x >= 0 && x <= 1e12 && !is_negative_decimal(o.x0); },
      "the initial gap must lie in [0, 1e12]");
  const double v0 = parse_checked<double>(
      "--v0", o.v0, [](double v) { return std::abs(v) <= 1e6; }, "the initial velocity must lie in [-1e6, 1e6]");
  const double t0 = parse_option<double>("--t0", o.t0);
  const si_scales u = parse_si_scales(units_given(o), argument_style::option);
  if (moreau) positive("--h", o.h);
  // Open the files first: an unwritable path fails before any work.
  std::unique_ptr<output_file> series_file = open_output(o.out);
  std::unique_ptr<output_file> impacts_file = open_output(o.impacts);
  std::unique_ptr<output_file> figure_file = open_figure(o.plot);
  const result r = moreau ? simulate_moreau(o, p, t0, t_end, x0, v0, u) : simulate_event(o, p, t0, t_end, x0, v0, u);
  if (series_file) {
    series_file->stream() << r.series;
    series_file->commit();
  }
  if (impacts_file) {
    impacts_file->stream() << r.impacts;
    impacts_file->commit();
  }
  if (figure_file) {
    std::vector<double> gap(r.ball.size());
    for (std::size_t i = 0; i < gap.size(); ++i) gap[i] = r.ball[i] - r.table[i];
    double lo = 0, hi = 0;
    for (double b : o.plot_gap ? gap : r.ball) hi = std::max(hi, b);
    if (!o.plot_gap) {
      for (double t : r.table) lo = std::min(lo, t);
    }
    const double t_first = r.t.empty() ? t0 : r.t.front();
    const double t_last = r.t.empty() ? t0 + t_end : r.t.back();
    const std::string method = o.method == "moreau" ? "Moreau time-stepping, h = " + o.h : "exact (event-driven)";
    plot::figure f(
        fmt::format("{}: \u03ba = {}, r = {}", method, kappa_text(units_given(o), argument_style::option), o.r),
        {t_first, t_last > t_first ? t_last : t_first + 1, "t (excitation periods)"},
        {lo - 0.05 * (hi - lo + 1e-9), hi + 0.05 * (hi - lo + 1e-9),
         o.plot_gap ? "gap \u03be (2\u03c0\u00b2g/\u03a9\u00b2)" : "height (2\u03c0\u00b2g/\u03a9\u00b2)"});
    if (o.plot_gap) {
      f.line(r.t, gap, {0.1, 0.25, 0.8}, 1.5, "gap");
    } else {
      f.line(r.t, r.table, {0.55, 0.55, 0.55}, 1.2, "table");
      f.line(r.t, r.ball, {0.1, 0.25, 0.8}, 1.5, "ball");
    }
    save_figure(f, *figure_file);
  }
  if (o.summary) {
    out << r.summary;
  } else if (o.intervals) {
    constexpr double resolution = 0.1;  // periods: the intervals of the paper's Fig. 2 differ by more
    const std::map<std::int64_t, std::int64_t> counts = interval_counts(r.event_times, resolution);
    std::string list;
    for (const auto& [k, c] : counts) {
      list += fmt::format("{}{:.1f}x{}", list.empty() ? "" : " ", static_cast<double>(k) * resolution, c);
    }
    out << fmt::format("events,distinct_intervals,intervals\n{},{},{}\n", r.event_times.size(), counts.size(), list);
  } else if (!series_file) {
    out << r.series;
  }
}

}  // namespace chatter::cli
