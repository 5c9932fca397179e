// orbit(): an orbit of P (under an accumulation policy) or of P^-1 as numpy arrays, the CLI's
// 'orbit' columns: row 0 is the start, row j the state after step j. With precision='auto' the
// proven orbit on balls, the CLI's auto columns as decimal strings.
#include <variant>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/proven_orbit.hpp"
#include "chatter/io/decimal_text.hpp"
#include "convert.hpp"
#include "decimal_arguments.hpp"

namespace chatter::python {
namespace {

struct orbit_columns {
  py::object tau, w, flight_time, event, tail_impacts;
  std::int64_t steps = 0;  // steps taken (fewer than n where the orbit ended early)
  std::string last;        // the event of the last step (rest, escape or stuck where it ended early)
};

// n at most this: a row takes 81 bytes in double (three float64 columns, tail_impacts, a <U12
// event and the event while it runs), so 10^8 rows take 8 GB.
constexpr std::int64_t max_orbit_rows = 100000000;

template <real_number Real>
orbit_columns run_orbit(const py::handle& kappa, const py::handle& r, const py::handle& tau, const py::handle& w,
                        std::int64_t n, zeno_policy policy, bool inverse) {
  const impact_map<Real> map(parameters<Real>(
      checked_argument<Real>("kappa", kappa, parameters<Real>::valid_kappa, parameters<Real>::kappa_rule),
      checked_argument<Real>("r", r, parameters<Real>::valid_r, parameters<Real>::r_rule)));
  const impact_state<Real> x0{real_argument<Real>("tau", tau),
                              checked_argument<Real>(
                                  "w", w, [](const Real& v) { return !(v < Real(0)); }, velocity_rule)};
  const zeno_map<Real> forward(map, policy);
  const std::vector<py::ssize_t> rows_shape{static_cast<py::ssize_t>(n + 1)};
  real_rows<Real> taus(rows_shape), ws(rows_shape), times(rows_shape);
  py::array_t<std::int64_t> tails(n + 1);
  std::int64_t* tail = tails.mutable_data();
  std::vector<event> events(static_cast<std::size_t>(n + 1));
  orbit_end<Real> end;
  {
    const py::gil_scoped_release free;
    taus.set(0, x0.tau);
    ws.set(0, x0.w);
    times.set(0, Real(0));
    tail[0] = 0;
    auto step = [&](const impact_state<Real>& x) { return inverse ? map.backward(x) : forward(x); };
    end = iterate_periodic<Real>(step, x0, n, [&](std::int64_t j, const step_result<Real>& s) {
      taus.set(static_cast<std::size_t>(j), s.state.tau);
      ws.set(static_cast<std::size_t>(j), s.state.w);
      times.set(static_cast<std::size_t>(j), s.flight_time);
      tail[j] = s.tail_impacts;
      events[static_cast<std::size_t>(j)] = s.what;
      if (j % signal_check_interval == 0) check_signals();
    });
  }
  const std::int64_t rows = end.steps + 1;
  events.resize(static_cast<std::size_t>(rows));
  py::array event_names = event_column(events, {static_cast<py::ssize_t>(rows)}, false);
  event_names[py::int_(0)] = py::str("start");
  return {taus.head(rows),
          ws.head(rows),
          times.head(rows),
          event_names,
          tails[py::slice(0, rows, 1)],
          end.steps,
          std::string(to_string(end.last))};
}

// The CLI's --precision auto rows: each value with the digits its radius leaves correct and the
// radius, as text; the start as given.
struct proven_orbit_columns {
  py::object tau, tau_radius, w, w_radius, flight_time, flight_time_radius, event, tail_impacts;
  std::int64_t steps = 0;
  std::string last;
  int digits = 0;
  bool proven = false;
  std::string reason;
};

proven_orbit_columns run_proven_orbit(const py::handle& kappa, const py::handle& r, const py::handle& tau,
                                      const py::handle& w, std::int64_t n, zeno_policy policy, bool inverse,
                                      int max_digits) {
  check_proven_orbit("n", n, "zeno", policy, "precision");
  proven_orbit_request q;
  q.kappa = parse_decimal_value("kappa", decimal_argument("kappa", kappa), valid_kappa_enclosure,
                                parameters<double>::kappa_rule);
  q.r = parse_decimal_value("r", decimal_argument("r", r), valid_r_enclosure, parameters<double>::r_rule);
  q.tau = parse_decimal_value("tau", decimal_argument("tau", tau), any_enclosure, "");
  q.w = parse_decimal_value("w", decimal_argument("w", w), valid_velocity_enclosure, velocity_rule);
  q.impacts = n;
  q.policy = policy;
  q.inverse = inverse;
  q.max_digits = max_digits;
  proven_orbit p;
  std::vector<std::string> taus, tau_radii, ws, w_radii, times, time_radii;
  {
    const py::gil_scoped_release free;
    p = compute_proven_orbit(q);
    const precision_scope<ball> scope(static_cast<unsigned>(p.digits));
    taus = {q.tau.first};
    tau_radii = {radius_text(q.tau.enclose())};
    ws = {q.w.first};
    w_radii = {radius_text(q.w.enclose())};
    times = {"0"};
    time_radii = {"0"};
    for (const step_result<ball>& s : p.steps) {
      taus.push_back(proven_value_text(s.state.tau));
      tau_radii.push_back(radius_text(s.state.tau));
      ws.push_back(proven_value_text(s.state.w));
      w_radii.push_back(radius_text(s.state.w));
      times.push_back(proven_value_text(s.flight_time));
      time_radii.push_back(radius_text(s.flight_time));
    }
  }
  const auto rows = static_cast<py::ssize_t>(p.steps.size() + 1);
  std::vector<std::string_view> events{"start"};
  std::vector<std::int64_t> tails{0};
  for (const step_result<ball>& s : p.steps) {
    events.push_back(to_string(s.what));
    tails.push_back(s.tail_impacts);
  }
  return {text_column(taus, {rows}, false),
          text_column(tau_radii, {rows}, false),
          text_column(ws, {rows}, false),
          text_column(w_radii, {rows}, false),
          text_column(times, {rows}, false),
          text_column(time_radii, {rows}, false),
          name_column(events, {rows}, false),
          int_column(tails, {rows}, false),
          static_cast<std::int64_t>(p.steps.size()),
          std::string(to_string(p.end.last)),
          p.digits,
          p.proven,
          p.reason};
}

py::object orbit(const py::handle& kappa, const py::handle& r, const py::handle& tau, const py::handle& w,
                 const py::handle& n, const py::handle& zeno, const py::handle& precision, bool inverse,
                 const py::handle& max_digits) {
  const std::int64_t impacts = whole_argument("n", n, 1, max_orbit_rows);
  const zeno_policy policy = parse_zeno_policy("zeno", argument_text(zeno));
  if (inverse && policy != zeno_policy::resolve) {
    throw error("zeno: accumulation points are met by the forward map only, not with inverse=True");
  }
  const precision_choice p = precision_argument(precision, {.proven = true});
  const int ladder = max_digits_argument(max_digits, p.proven());
  if (p.proven()) return py::cast(run_proven_orbit(kappa, r, tau, w, impacts, policy, inverse, ladder));
  return py::cast(
      with_precision(p, [&]<class Real>() { return run_orbit<Real>(kappa, r, tau, w, impacts, policy, inverse); }));
}

}  // namespace

void bind_orbit(py::module_& m) {
  py::class_<orbit_columns>(m, "Orbit",
                            "An orbit as arrays of one row per state: row 0 the start (event 'start'), row j the "
                            "state after step j. Where the orbit ends early (rest, escape, stuck) the arrays end "
                            "there.")
      .def_readonly("tau", &orbit_columns::tau, "impact phases, absolute")
      .def_readonly("w", &orbit_columns::w, "post-impact velocities")
      .def_readonly("flight_time", &orbit_columns::flight_time,
                    "the flight's duration; of an accumulation, the duration of the summed chattering tail")
      .def_readonly("event", &orbit_columns::event, "the step's event (as the CLI's 'event' column)")
      .def_readonly("tail_impacts", &orbit_columns::tail_impacts,
                    "of an accumulation, the impacts of its tail a double iteration would take before underflowing")
      .def_readonly("steps", &orbit_columns::steps, "steps taken")
      .def_readonly("last", &orbit_columns::last, "the event of the last step")
      .def("__len__", [](const orbit_columns& o) { return o.steps + 1; });
  py::class_<proven_orbit_columns>(
      m, "ProvenOrbit",
      "An orbit proven on balls (precision='auto') as the CLI's auto columns: one row per state, row 0 the start "
      "as given, row j the state after step j, each value a decimal str with only the digits its radius leaves "
      "correct (to one unit in the last) and its radius beside it.")
      .def_readonly("tau", &proven_orbit_columns::tau, "impact phases, absolute (str)")
      .def_readonly("tau_radius", &proven_orbit_columns::tau_radius, "their radii (str)")
      .def_readonly("w", &proven_orbit_columns::w, "post-impact velocities (str)")
      .def_readonly("w_radius", &proven_orbit_columns::w_radius, "their radii (str)")
      .def_readonly("flight_time", &proven_orbit_columns::flight_time,
                    "the flight's duration; of an accumulation, the duration of the summed chattering tail (str)")
      .def_readonly("flight_time_radius", &proven_orbit_columns::flight_time_radius, "their radii (str)")
      .def_readonly("event", &proven_orbit_columns::event, "the step's event (as the CLI's 'event' column)")
      .def_readonly("tail_impacts", &proven_orbit_columns::tail_impacts,
                    "of an accumulation, the impacts of its tail a double iteration would take before underflowing")
      .def_readonly("steps", &proven_orbit_columns::steps, "steps taken")
      .def_readonly("last", &proven_orbit_columns::last, "the event of the last step")
      .def_readonly("digits", &proven_orbit_columns::digits, "working decimal digits of the last run")
      .def_readonly("proven", &proven_orbit_columns::proven,
                    "True iff every step asked for (or up to a final rest, escape or stuck) was decided on balls "
                    "with at least 17 correct digits")
      .def_readonly("reason", &proven_orbit_columns::reason, "not proven: why")
      .def("__len__", [](const proven_orbit_columns& o) { return o.steps + 1; });
  m.def("orbit", &orbit, py::arg("kappa"), py::arg("r"), py::arg("tau") = 0.0, py::arg("w") = 1.0, py::kw_only(),
        py::arg("n"), py::arg("zeno") = "resolve", py::arg("precision") = "double", py::arg("inverse") = false,
        py::arg("max_digits") = py::none(),
        "n steps of P from (tau, w) under the accumulation policy zeno ('resolve', 'stall' or 'underflow'), or of "
        "P^-1 with inverse=True, on the reduced phase (iterate_periodic), as the CLI's 'orbit'. Returns an Orbit "
        "whose arrays have the CLI's columns n, tau, w, flight_time, event, tail_impacts (float64 in double, "
        "mpmath.mpf beyond it). kappa, r, tau, w: floats (exact) or decimal strings (read in the precision); n "
        "from 1 to 10^8 (the arrays take 81 bytes per row in double). The GIL is released while the orbit runs.\n\n"
        "precision='auto' computes the orbit on balls (Arb), as the CLI's --precision auto: kappa, r, tau and w are "
        "decimals, a str as typed, a float its exact binary value written out in full (0.8 is "
        "0.8000000000000000444089209850062616169452667236328125); every decision of every step is made on "
        "enclosures, and the digits are doubled until all n steps are decided with at least 17 correct digits, up "
        "to max_digits (20 to 100000, default 20000; only with 'auto'); n at most 100000, zeno 'resolve' or "
        "'stall' (underflow is a floating-point artefact). Returns a ProvenOrbit: the CLI's auto columns tau, "
        "tau_radius, w, w_radius, flight_time, flight_time_radius as arrays of decimal str (every digit shown "
        "proven, to one unit in the last), event, tail_impacts, and its summary steps, last, digits, proven (False "
        "where the ladder's limit came first) and reason.");
}

}  // namespace chatter::python
