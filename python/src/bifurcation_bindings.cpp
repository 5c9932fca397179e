// bifurcation(): the CLI's brute-force diagram (library brute_force) as numpy arrays shaped
// [kappa][initial condition][record], on a grid 'A:B:N' as the CLI takes it or on any list of
// kappa values.
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "batch.hpp"
#include "bindings.hpp"
#include "chatter/analysis/brute_force.hpp"
#include "chatter/io/grid_text.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

constexpr const char* bifurcation_doc =
    "The brute-force bifurcation diagram of the CLI's 'bifurcation' (paper, section 4; double precision): for "
    "each kappa and each of initial_conditions starts (tau0 in [0, 1), w0 in [0, w0_max), drawn from seed alone, "
    "the same for every kappa) P is iterated under the accumulation policy zeno ('resolve', 'stall' or "
    "'underflow') through transient impacts, then the next record impacts are recorded.\n\n"
    "kappa: a grid 'A:B:N' (str) of N values from A to B, computed as the CLI computes them, so that the "
    "diagram is the CLI's to the last bit; a tuple (A, B, N), the same grid; or any other float, list or "
    "numpy array of kappa values (>= 0, any order, empty allowed), taken as they are.\n"
    "r: 0 < r < 1. transient: 0 to 1e12; record: 1 to 1e9; initial_conditions: 1 to 1e9; seed: a whole number "
    ">= 0; w0_max > 0; threads: 0 (all cores) to 1024, the result does not depend on it. As in the CLI, "
    "len(kappa) x initial_conditions x record is at most 2e8 points and len(kappa) x initial_conditions x "
    "(transient + record) at most 1e11 impacts. A bad argument raises ValueError with the CLI's message.\n\n"
    "Returns a Diagram whose arrays are shaped [kappa][ic][n] (n = 0 is the CLI's n = 1), the CLI's columns: "
    "flight_time, phase (tau mod 1 of the impact), w (post-impact velocity) as float64, event as str; kappa "
    "(float64, one per row), and the starts tau0 and w0 (one per ic). An orbit that ends early (stuck under "
    "zeno='stall', or resting) repeats its last state with flight time 0.\n\n"
    "The GIL is released while the diagram is computed.";

// A count in the CLI's messages' form ("{:.3g}" there).
std::string three_digits(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", x);
  return text;
}

struct diagram {
  py::object kappa, flight_time, phase, w, event, tau0, w0;
};

inline constexpr std::int64_t max_kappa_points = 1000000000;  // the CLI's limit on A:B:N
inline constexpr double max_points = 2e8;                     // memory: about 10 GB
inline constexpr double max_impacts = 1e11;                   // about an hour on two cores

// The kappa values: a grid as the CLI reads --kappa, or a list taken element by element.
std::vector<double> kappa_values(const py::handle& value) {
  const auto valid = parameters<double>::valid_kappa;
  const std::string_view rule = parameters<double>::kappa_rule;
  std::string grid_text;
  if (py::isinstance<py::str>(value)) {
    grid_text = value.cast<std::string>();
    if (grid_text.find(':') == std::string::npos) {
      throw error("kappa '" + grid_text + "': a grid A:B:N is needed here");
    }
  } else if (py::isinstance<py::tuple>(value)) {
    const auto t = py::reinterpret_borrow<py::tuple>(value);
    if (t.size() != 3) {
      throw error("kappa: a tuple is a grid (A, B, N); '" + argument_text(value) + "' has " + std::to_string(t.size()) +
                  " elements");
    }
    const auto n = whole_argument("kappa[2]", t[2], 1, max_kappa_points);
    grid_text = format_real(real_argument<double>("kappa[0]", t[0])) + ":" +
                format_real(real_argument<double>("kappa[1]", t[1])) + ":" + std::to_string(n);
  }
  std::vector<double> out;
  if (!grid_text.empty()) {
    linear_grid<double> g{0, 0, 1};
    try {
      g = parse_grid<double>(grid_text);
    } catch (const error& e) {
      throw error("kappa: " + std::string(e.what()));
    }
    if (!valid(g.first) || !valid(g.last)) throw error("kappa '" + grid_text + "': " + std::string(rule));
    return g.points();
  }
  const batch<double> b = read_batch<double>({{"kappa", value}});
  out = b.values.front();
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!valid(out[i])) {
      throw error(element_name("kappa", b.scalar, i) + " '" + value_text(out[i]) + "': " + std::string(rule));
    }
  }
  return out;
}

diagram bifurcation(const py::handle& kappa, const py::handle& r, const py::handle& transient, const py::handle& record,
                    const py::handle& initial_conditions, const py::handle& zeno, const py::handle& seed,
                    const py::handle& w0_max, const py::handle& threads) {
  const std::vector<double> kappas = kappa_values(kappa);
  brute_force_settings<double> s{
      {0, 0, 1}, checked_argument<double>("r", r, parameters<double>::valid_r, parameters<double>::r_rule)};
  s.transient = whole_argument("transient", transient, 0, 1000000000000);
  s.record = whole_argument("record", record, 1, 1000000000);
  s.initial_conditions = whole_argument("initial_conditions", initial_conditions, 1, 1000000000);
  s.zeno = parse_zeno_policy("zeno", argument_text(zeno));
  s.seed = static_cast<std::uint64_t>(whole_argument("seed", seed, 0, std::numeric_limits<std::int64_t>::max()));
  s.w0_max = checked_argument<double>("w0_max", w0_max, is_positive, positive_rule);
  const unsigned thread_number = thread_count(static_cast<int>(whole_argument("threads", threads, 0, 1024)));
  const auto k_n = static_cast<std::int64_t>(kappas.size());
  const double points =
      static_cast<double>(k_n) * static_cast<double>(s.initial_conditions) * static_cast<double>(s.record);
  if (points > max_points) {
    throw error(std::to_string(k_n) + " kappa x " + std::to_string(s.initial_conditions) + " initial conditions x " +
                std::to_string(s.record) + " records = " + three_digits(points) +
                " points: more than the limit of 2e8 (about 10 GB in memory)");
  }
  const double impacts = static_cast<double>(k_n) * static_cast<double>(s.initial_conditions) *
                         (static_cast<double>(s.transient) + static_cast<double>(s.record));
  if (impacts > max_impacts) {
    throw error(std::to_string(k_n) + " kappa x " + std::to_string(s.initial_conditions) + " initial conditions x (" +
                std::to_string(s.transient) + " + " + std::to_string(s.record) + ") impacts = " +
                three_digits(impacts) + " impacts: more than the limit of 1e+11 (hours of work; split the grid)");
  }
  const std::int64_t per_kappa = s.initial_conditions * s.record;
  std::vector<diagram_point<double>> points_out(static_cast<std::size_t>(k_n * per_kappa));
  {
    const py::gil_scoped_release free;
    // brute_force's loop over any kappa values: each a one-point grid, whose [0] is the value itself.
    parallel_for(
        k_n, thread_number,
        [&](std::int64_t k) {
          brute_force_settings<double> one = s;
          one.kappa = {kappas[static_cast<std::size_t>(k)], kappas[static_cast<std::size_t>(k)], 1};
          for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
            brute_force_trajectory(one, 0, ic, &points_out[static_cast<std::size_t>(k * per_kappa + ic * s.record)]);
          }
        },
        [](std::int64_t) {});
  }
  const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(k_n), static_cast<py::ssize_t>(s.initial_conditions),
                                       static_cast<py::ssize_t>(s.record)};
  py::array_t<double> flight(shape), phase(shape), w(shape);
  std::vector<event> events;
  events.reserve(points_out.size());
  double* f = flight.mutable_data();
  double* ph = phase.mutable_data();
  double* wv = w.mutable_data();
  for (std::size_t i = 0; i < points_out.size(); ++i) {
    f[i] = points_out[i].flight_time;
    ph[i] = points_out[i].phase;
    wv[i] = points_out[i].w;
    events.push_back(points_out[i].what);
  }
  std::vector<double> tau0, w0;
  for (std::int64_t ic = 0; ic < s.initial_conditions; ++ic) {
    const impact_state<double> x = brute_force_initial_condition(s, ic);
    tau0.push_back(x.tau);
    w0.push_back(x.w);
  }
  const auto ics = static_cast<py::ssize_t>(s.initial_conditions);
  return {real_column(kappas, {static_cast<py::ssize_t>(k_n)}, false),
          flight,
          phase,
          w,
          event_column(events, shape, false),
          real_column(tau0, {ics}, false),
          real_column(w0, {ics}, false)};
}

}  // namespace

void bind_bifurcation(py::module_& m) {
  py::class_<diagram>(m, "Diagram",
                      "A brute-force bifurcation diagram: arrays shaped [kappa][ic][n] (see "
                      "help(chatter.bifurcation)).")
      .def_readonly("kappa", &diagram::kappa, "the kappa values, one per first index")
      .def_readonly("flight_time", &diagram::flight_time, "the recorded flights' durations")
      .def_readonly("phase", &diagram::phase, "tau mod 1 of the recorded impacts")
      .def_readonly("w", &diagram::w, "the post-impact velocities")
      .def_readonly("event", &diagram::event, "the steps' events (as the CLI's 'event' column)")
      .def_readonly("tau0", &diagram::tau0, "the initial phases, one per ic")
      .def_readonly("w0", &diagram::w0, "the initial velocities, one per ic");
  m.def("bifurcation", &bifurcation, py::arg("kappa"), py::arg("r"), py::kw_only(), py::arg("transient") = 1000,
        py::arg("record") = 10, py::arg("initial_conditions") = 10, py::arg("zeno") = "resolve", py::arg("seed") = 1,
        py::arg("w0_max") = 5.0, py::arg("threads") = 0, bifurcation_doc);
}

}  // namespace chatter::python
