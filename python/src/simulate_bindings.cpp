// simulate(): the motion in time as the CLI's 'simulate' computes it (double only, as there), its
// time series and impacts table as numpy columns, the counts of --summary and the intervals of
// --intervals.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>  // intervals: a list of (D, count)

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/event_intervals.hpp"
#include "chatter/io/units_text.hpp"
#include "chatter/time/moreau.hpp"
#include "chatter/time/motion.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

// The CLI's footer, so that help(chatter.simulate) says what --help says.
constexpr const char* simulate_doc =
    "The motion in time from the gap x0 and relative velocity v0 at t0 over t_end excitation periods, as the "
    "CLI's 'simulate' (double precision, as there): method='event' is the exact event-driven motion with "
    "accumulation points under zeno ('resolve', 'stall' or 'underflow'); method='moreau' is Moreau's "
    "time-stepping with step h (periods).\n\n"
    "Arguments as the CLI's options: kappa >= 0, 0 < r < 1, t_end > 0, x0 in [0, 1e12], v0 in [-1e6, 1e6], "
    "h > 0 (and t_end / h at most 1e11 steps), samples from 1 to 1e8; floats are exact, decimal strings are "
    "read as the CLI reads them. zeno (default 'resolve') goes with method='event' only, h (default 1e-4) "
    "with method='moreau' only. A bad argument raises ValueError with the CLI's message.\n\n"
    "In SI units: g [m/s^2] and omega [rad/s] (both or neither) add the columns t_s, gap_m, velocity_m_s, "
    "table_m and ball_m (the length unit is 2 pi^2 g / omega^2); amplitude A [m] with g and omega gives kappa = "
    "A omega^2 / g instead of kappa (then pass r and t_end by keyword, or kappa=None).\n\n"
    "Returns a Simulation:\n"
    "  time series (samples + 1 rows as the CLI writes them; float64): t (periods), gap (xi), velocity (w), "
    "table, ball (ball = gap + table), dimensionless;\n"
    "  impacts table (as --impacts): impact_n (int64), impact_tau (impact phase, absolute), impact_w "
    "(post-impact velocity), impact_event (str), impact_detail (int64: tail impacts of an accumulation; steps "
    "of a Moreau contact phase);\n"
    "  counts (as --summary): steps, impacts, contact_phases, accumulations and last (event only, else None);\n"
    "  event_times: the accumulation points (event) or starts of contact phases (moreau), and intervals (as "
    "--intervals): (D, count) pairs in increasing D for the intervals between successive event_times, each "
    "rounded to 0.1 period.\n\n"
    "The GIL is released while the motion runs.";

struct simulation {
  py::object t, gap, velocity, table, ball;
  py::object t_s = py::none(), gap_m = py::none(), velocity_m_s = py::none(), table_m = py::none(),
             ball_m = py::none();  // with g and omega
  py::object impact_n, impact_tau, impact_w, impact_event, impact_detail;
  std::int64_t steps = 0, impacts = 0, contact_phases = 0;
  py::object accumulations = py::none(), last = py::none();
  py::object event_times;
  std::vector<std::pair<double, std::int64_t>> intervals;
};

// What the run leaves before it becomes Python objects (filled with the GIL released).
struct run_rows {
  std::vector<double> t, gap, velocity, table, ball;
  std::vector<std::int64_t> n, detail;
  std::vector<double> tau, w;
  std::vector<std::string_view> what;  // literals and to_string(event): static storage
  std::vector<double> event_times;

  void sample(double time, double g, double v, double tb) {
    t.push_back(time);
    gap.push_back(g);
    velocity.push_back(v);
    table.push_back(tb);
    ball.push_back(g + tb);
  }
  void impact(double time, double velocity_after, std::string_view name, std::int64_t d) {
    n.push_back(static_cast<std::int64_t>(n.size()) + 1);
    tau.push_back(time);
    w.push_back(velocity_after);
    what.emplace_back(name);
    detail.push_back(d);
  }
};

struct run_counts {
  std::int64_t steps = 0, impacts = 0, contact_phases = 0, accumulations = 0;
  event last = event::flight;
};

// A one-dimensional column of the run's rows.
py::object float_rows(const std::vector<double>& v) {
  return real_column(v, {static_cast<py::ssize_t>(v.size())}, false);
}
py::object int_rows(const std::vector<std::int64_t>& v) {
  return int_column(v, {static_cast<py::ssize_t>(v.size())}, false);
}

run_counts run_event(const parameters<double>& p, zeno_policy policy, double t0, double t_end, double x0, double v0,
                     std::int64_t samples, run_rows& rows) {
  const zeno_map<double> z{impact_map<double>{p}, policy};
  motion<double> m{p};
  std::int64_t n = 0;
  const simulation_counts<double> c =
      simulate_events(m, z, t0, x0, v0, t0 + t_end, [&](const impact_state<double>&, const step_result<double>& s) {
        ++n;
        if (n % signal_check_interval == 0) check_signals();
        rows.impact(s.state.tau, s.state.w, to_string(s.what), s.tail_impacts);
        if (s.what == event::accumulation) rows.event_times.push_back(s.state.tau);
      });
  for (const motion_sample<double>& s : m.sample(samples, t0 + t_end)) rows.sample(s.t, s.gap, s.velocity, s.table);
  return {n, c.impacts, c.contact_phases, c.accumulations, c.last};
}

run_counts run_moreau(const parameters<double>& p, double h, double t0, double x0, double v0, std::int64_t samples,
                      std::int64_t steps, run_rows& rows) {
  const moreau_scheme<double> scheme(p, h, t0);
  moreau_bookkeeping<double> book;
  const std::int64_t stride = std::max<std::int64_t>(1, steps / samples);
  rows.sample(t0, x0, v0, table_position(p.kappa(), t0));
  std::int64_t contact_start = 0;
  std::int64_t previous_run = 0;
  scheme.run({0, x0, v0}, steps, [&](const moreau_state<double>& s) {
    if (s.k % (16 * signal_check_interval) == 0) check_signals();  // a step costs nanoseconds
    if (book.record(s)) {
      rows.impact(scheme.time(s.k), s.velocity, "impact", 1);
      contact_start = s.k;
    }
    if (book.run == 0 && previous_run >= 2) {
      rows.impact(scheme.time(contact_start), 0, "contact", previous_run);
      rows.event_times.push_back(scheme.time(contact_start));
    }
    previous_run = book.run;
    if (s.k % stride == 0) {
      const double t = scheme.time(s.k);
      rows.sample(t, s.gap, s.velocity, table_position(p.kappa(), t));
    }
  });
  if (book.run >= 2) {  // a contact phase still going at the end
    rows.impact(scheme.time(contact_start), 0, "contact", book.run);
    rows.event_times.push_back(scheme.time(contact_start));
  }
  return {steps, book.impacts, book.contact_phases, 0, event::flight};
}

constexpr double default_moreau_step = 1e-4;  // periods, the CLI's --h

// A column in SI units: the dimensionless one times a factor.
py::object scaled_rows(const std::vector<double>& v, double factor) {
  std::vector<double> x(v.size());
  std::transform(v.begin(), v.end(), x.begin(), [&](double y) { return y * factor; });
  return float_rows(x);
}

// The keyword's text, empty where it is None (not given).
std::string given_text(const py::handle& value) { return value.is_none() ? std::string() : argument_text(value); }

simulation simulate(const py::handle& kappa_value, const py::handle& r, const py::handle& t_end_value,
                    const py::handle& t0_value, const py::handle& x0_value, const py::handle& v0_value,
                    const py::handle& method_value, const py::handle& h_value, const py::handle& zeno_value,
                    const py::handle& samples_value, const py::handle& amplitude, const py::handle& g,
                    const py::handle& omega) {
  const bool moreau = parse_choice("method", argument_text(method_value), {"event", "moreau"}) == 1;
  // As the CLI, an option the method does not use is refused when given at all (None: not given).
  if (moreau && !zeno_value.is_none()) throw error("zeno: accumulation points are resolved by method='event' only");
  if (!moreau && !h_value.is_none()) {
    throw error("h: the time step belongs to method='moreau'; method='event' has no step");
  }
  const zeno_policy policy =
      zeno_value.is_none() ? zeno_policy::resolve : parse_zeno_policy("zeno", argument_text(zeno_value));
  const unit_text units{given_text(kappa_value), given_text(amplitude), given_text(g), given_text(omega)};
  const std::string kappa_from = kappa_text(units, argument_style::keyword);
  // A float kappa is read as its exact value; one from the amplitude as the decimal the CLI forms.
  const py::object kappa =
      kappa_value.is_none() ? py::object(py::str(kappa_from)) : py::reinterpret_borrow<py::object>(kappa_value);
  const parameters<double> p = parameter_arguments<double>(kappa, r);
  const double t_end = checked_argument<double>("t_end", t_end_value, is_positive, positive_rule);
  // Beyond these a flight spans more than 1e6 periods, where double cannot resolve the phase.
  const std::string x0_text = argument_text(x0_value);
  const double x0 = checked_argument<double>(
      "x0", x0_value, [&](double x) { return x >= 0 && x <= 1e12 && !is_negative_decimal(x0_text); },
      "the initial gap must lie in [0, 1e12]");
  const double v0 = checked_argument<double>(
      "v0", v0_value, [](double v) { return std::abs(v) <= 1e6; }, "the initial velocity must lie in [-1e6, 1e6]");
  const double t0 = real_argument<double>("t0", t0_value);
  const double h =
      h_value.is_none() ? default_moreau_step : checked_argument<double>("h", h_value, is_positive, positive_rule);
  const std::int64_t samples = whole_argument("samples", samples_value, 1, 100000000);
  const si_scales u = parse_si_scales(units, argument_style::keyword);
  std::int64_t steps = 0;
  if (moreau) {
    const double steps_wanted = std::ceil(t_end / h);
    if (steps_wanted > 1e11) {
      throw error("t_end / h = " + format_real(steps_wanted) + " steps: more than the limit of 1e11");
    }
    steps = static_cast<std::int64_t>(steps_wanted);
  }
  run_rows rows;
  run_counts c;
  {
    const py::gil_scoped_release free;
    c = moreau ? run_moreau(p, h, t0, x0, v0, samples, steps, rows)
               : run_event(p, policy, t0, t_end, x0, v0, samples, rows);
  }
  simulation out;
  out.t = float_rows(rows.t);
  out.gap = float_rows(rows.gap);
  out.velocity = float_rows(rows.velocity);
  out.table = float_rows(rows.table);
  out.ball = float_rows(rows.ball);
  if (u.dimensional) {
    out.t_s = scaled_rows(rows.t, u.time);
    out.gap_m = scaled_rows(rows.gap, u.length);
    out.velocity_m_s = scaled_rows(rows.velocity, u.velocity);
    out.table_m = scaled_rows(rows.table, u.length);
    out.ball_m = scaled_rows(rows.ball, u.length);
  }
  out.impact_n = int_rows(rows.n);
  out.impact_tau = float_rows(rows.tau);
  out.impact_w = float_rows(rows.w);
  out.impact_event = name_column(rows.what, {static_cast<py::ssize_t>(rows.what.size())}, false);
  out.impact_detail = int_rows(rows.detail);
  out.steps = c.steps;
  out.impacts = c.impacts;
  out.contact_phases = c.contact_phases;
  if (!moreau) {
    out.accumulations = py::int_(c.accumulations);
    out.last = py::str(std::string(to_string(c.last)));
  }
  out.event_times = float_rows(rows.event_times);
  constexpr double resolution = 0.1;  // periods, as the CLI's --intervals
  for (const auto& [k, count] : interval_counts(rows.event_times, resolution)) {
    out.intervals.emplace_back(static_cast<double>(k) * resolution, count);
  }
  return out;
}

}  // namespace

void bind_simulate(py::module_& m) {
  py::class_<simulation>(m, "Simulation",
                         "The motion in time: the time series, the impacts table, the counts and the intervals "
                         "of the CLI's 'simulate' (see help(chatter.simulate)).")
      .def_readonly("t", &simulation::t, "sample times (periods)")
      .def_readonly("gap", &simulation::gap, "the gap xi >= 0 between ball and table")
      .def_readonly("velocity", &simulation::velocity, "the relative velocity w")
      .def_readonly("table", &simulation::table, "the table's position -(kappa / 2 pi^2) sin 2 pi t")
      .def_readonly("ball", &simulation::ball, "the ball's height, gap + table")
      .def_readonly("t_s", &simulation::t_s, "with g and omega: the times in seconds (else None)")
      .def_readonly("gap_m", &simulation::gap_m, "the gap in metres")
      .def_readonly("velocity_m_s", &simulation::velocity_m_s, "the relative velocity in m/s")
      .def_readonly("table_m", &simulation::table_m, "the table's position in metres")
      .def_readonly("ball_m", &simulation::ball_m, "the ball's height in metres")
      .def_readonly("impact_n", &simulation::impact_n, "the impacts table's row number n, from 1")
      .def_readonly("impact_tau", &simulation::impact_tau, "the impact's phase (absolute time, periods)")
      .def_readonly("impact_w", &simulation::impact_w, "the post-impact velocity (0 for a contact phase)")
      .def_readonly("impact_event", &simulation::impact_event,
                    "the step's event (event: as the CLI's 'event' column; moreau: impact or contact)")
      .def_readonly("impact_detail", &simulation::impact_detail,
                    "tail impacts of an accumulation (event); steps of a contact phase (moreau)")
      .def_readonly("steps", &simulation::steps, "steps of P (event) or time steps (moreau)")
      .def_readonly("impacts", &simulation::impacts, "impacts")
      .def_readonly("contact_phases", &simulation::contact_phases, "contact phases")
      .def_readonly("accumulations", &simulation::accumulations, "accumulation points (event; None for moreau)")
      .def_readonly("last", &simulation::last, "the event of the last step (event; None for moreau)")
      .def_readonly("event_times", &simulation::event_times,
                    "accumulation points (event) or starts of contact phases (moreau)")
      .def_readonly("intervals", &simulation::intervals,
                    "(D, count) for each interval D between successive event_times, rounded to 0.1 period, "
                    "in increasing D");
  m.def("simulate", &simulate, py::arg("kappa") = py::none(), py::arg("r"), py::arg("t_end"), py::kw_only(),
        py::arg("t0") = 0.0, py::arg("x0") = 0.0, py::arg("v0") = 0.0, py::arg("method") = "event",
        py::arg("h") = py::none(), py::arg("zeno") = py::none(), py::arg("samples") = 2000,
        py::arg("amplitude") = py::none(), py::arg("g") = py::none(), py::arg("omega") = py::none(), simulate_doc);
}

}  // namespace chatter::python
