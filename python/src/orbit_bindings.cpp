// orbit(): an orbit of P (under an accumulation policy) or of P^-1 as numpy arrays, the CLI's
// 'orbit' columns: row 0 is the start, row j the state after step j.
#include <variant>

#include "batch.hpp"
#include "bindings.hpp"
#include "convert.hpp"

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

orbit_columns orbit(const py::handle& kappa, const py::handle& r, const py::handle& tau, const py::handle& w,
                    const py::handle& n, const py::handle& zeno, const py::handle& precision, bool inverse) {
  const std::int64_t impacts = whole_argument("n", n, 1, max_orbit_rows);
  const zeno_policy policy = parse_zeno_policy("zeno", argument_text(zeno));
  if (inverse && policy != zeno_policy::resolve) {
    throw error("zeno: accumulation points are met by the forward map only, not with inverse=True");
  }
  return with_precision(precision_argument(precision),
                        [&]<class Real>() { return run_orbit<Real>(kappa, r, tau, w, impacts, policy, inverse); });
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
  m.def("orbit", &orbit, py::arg("kappa"), py::arg("r"), py::arg("tau") = 0.0, py::arg("w") = 1.0, py::kw_only(),
        py::arg("n"), py::arg("zeno") = "resolve", py::arg("precision") = "double", py::arg("inverse") = false,
        "n steps of P from (tau, w) under the accumulation policy zeno ('resolve', 'stall' or 'underflow'), or of "
        "P^-1 with inverse=True, on the reduced phase (iterate_periodic), as the CLI's 'orbit'. Returns an Orbit "
        "whose arrays have the CLI's columns n, tau, w, flight_time, event, tail_impacts (float64 in double, "
        "mpmath.mpf beyond it). kappa, r, tau, w: floats (exact) or decimal strings (read in the precision); n "
        "from 1 to 10^8 (the arrays take 81 bytes per row in double). The GIL is released while the orbit runs.");
}

}  // namespace chatter::python
