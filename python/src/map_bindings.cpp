// ImpactMap: P and P^-1 on scalars or arrays of states.
#include <memory>
#include <variant>

#include "batch.hpp"
#include "bindings.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

// One step of the map for each state: arrays of the states' broadcast shape, or scalars. The
// events' names are made when first asked for: as numpy strings they take 48 bytes a state,
// more memory than the rest of the result.
struct step_columns {
  py::object tau, w, flight_time;
  std::shared_ptr<const std::vector<chatter::event>> events;
  std::vector<py::ssize_t> shape;
  bool scalar = true;
  py::object names = py::none();

  py::object event_names() {
    if (names.is_none()) names = event_column(*events, shape, scalar);
    return names;
  }
};

template <real_number Real>
class typed_map {
 public:
  typed_map(const py::handle& kappa, const py::handle& r) : map_(parameter_arguments<Real>(kappa, r)) {}

  const impact_map<Real>& map() const { return map_; }

  step_columns step(const py::handle& tau, const py::handle& w, direction d) const {
    batch<Real> b = read_batch<Real>({{"tau", tau}, {"w", w}});
    const std::size_t n = b.size();
    const std::vector<Real>& taus = b.values[0];
    const std::vector<Real>& ws = b.values[1];
    check_states(b);
    const std::vector<py::ssize_t> shape = b.scalar ? std::vector<py::ssize_t>{1} : b.shape;
    real_rows<Real> tau_out(shape), w_out(shape), time_out(shape);
    auto events = std::make_shared<std::vector<event>>(n);
    {
      const py::gil_scoped_release free;
      for (std::size_t i = 0; i < n; ++i) {
        const step_result<Real> s = map_.step({taus[i], ws[i]}, d);
        tau_out.set(i, s.state.tau);
        w_out.set(i, s.state.w);
        time_out.set(i, s.flight_time);
        (*events)[i] = s.what;
        if ((i + 1) % signal_check_interval == 0) check_signals();
      }
    }
    return {tau_out.column(b.scalar),
            w_out.column(b.scalar),
            time_out.column(b.scalar),
            std::move(events),
            b.shape,
            b.scalar};
  }

 private:
  impact_map<Real> map_;
};

using any_map = std::variant<typed_map<double>, typed_map<long double>, typed_map<quad>, typed_map<mpfr50>>;

class python_map {
 public:
  python_map(const py::handle& kappa, const py::handle& r, const py::handle& precision)
      : precision_(precision_argument(precision)),
        map_(with_precision(precision_, [&]<class Real>() { return any_map(typed_map<Real>(kappa, r)); })) {}

  step_columns forward(const py::handle& tau, const py::handle& w) const {
    return std::visit([&](const auto& m) { return m.step(tau, w, direction::forward); }, map_);
  }
  step_columns backward(const py::handle& tau, const py::handle& w) const {
    return std::visit([&](const auto& m) { return m.step(tau, w, direction::backward); }, map_);
  }
  py::object tau_d() const {
    return phase([](const auto& g) { return g.tau_d; });
  }
  py::object tau_a() const {
    return phase([](const auto& g) { return g.tau_a; });
  }
  py::object kappa() const {
    return std::visit([](const auto& m) { return to_python(m.map().params().kappa()); }, map_);
  }
  py::object r() const {
    return std::visit([](const auto& m) { return to_python(m.map().params().r()); }, map_);
  }
  const std::string& precision() const { return precision_.name; }

 private:
  template <class Field>
  py::object phase(Field&& field) const {
    return std::visit(
        [&](const auto& m) -> py::object {
          if (!m.map().phases().lifts_off) return py::none();
          return to_python(field(m.map().phases()));
        },
        map_);
  }

  precision_choice precision_;
  any_map map_;
};

}  // namespace

void bind_map(py::module_& m) {
  py::class_<step_columns>(m, "StepResult",
                           "One step of P or P^-1 for each state: arrays of the states' broadcast shape (float64 in "
                           "double, mpmath.mpf beyond it), or scalars where tau and w were scalars.")
      .def_readonly("tau", &step_columns::tau, "the next (forward) or previous (backward) impact phase, absolute")
      .def_readonly("w", &step_columns::w, "its post-impact velocity")
      .def_readonly("flight_time", &step_columns::flight_time, "the flight's duration in periods (0 for rest)")
      .def_property_readonly(
          "event", &step_columns::event_names,
          "flight, grazing, stick, rest, escape, accumulation, stuck or undecided (as the CLI's 'event')")
      .def("__repr__", [](step_columns& s) {
        return "StepResult(tau=" + py::repr(s.tau).cast<std::string>() + ", w=" + py::repr(s.w).cast<std::string>() +
               ", flight_time=" + py::repr(s.flight_time).cast<std::string>() +
               ", event=" + py::repr(s.event_names()).cast<std::string>() + ")";
      });
  py::class_<python_map>(m, "ImpactMap",
                         "The impact maps P (forward) and P^-1 (backward) at (kappa, r) in one precision.\n\n"
                         "kappa (>= 0) and r (0 < r < 1) are floats (their exact double value) or decimal strings "
                         "(read in the precision, as the CLI reads them); precision is 'double', 'long-double', "
                         "'quad' or 'mpfr50'. Bad arguments raise ValueError with the CLI's message.")
      .def(py::init<py::handle, py::handle, py::handle>(), py::arg("kappa"), py::arg("r"),
           py::arg("precision") = "double")
      .def("forward", &python_map::forward, py::arg("tau"), py::arg("w"),
           "P on states (tau, w): scalars or arrays that broadcast together. The GIL is released while the map "
           "runs.")
      .def("backward", &python_map::backward, py::arg("tau"), py::arg("w"), "P^-1 on states (tau, w), as forward.")
      .def_property_readonly("tau_d", &python_map::tau_d, "the detachment phase in [0, 1) (None for kappa <= 1)")
      .def_property_readonly("tau_a", &python_map::tau_a, "the attachment phase in [0, 1) (None for kappa <= 1)")
      .def_property_readonly("kappa", &python_map::kappa, "kappa as the map holds it")
      .def_property_readonly("r", &python_map::r, "r as the map holds it")
      .def_property_readonly("precision", &python_map::precision, "the precision's name");
}

}  // namespace chatter::python
