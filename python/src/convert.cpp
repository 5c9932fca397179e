#include "convert.hpp"

#include <cmath>

namespace chatter::python {

std::string argument_text(py::handle value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::repr(value).cast<std::string>();
}

std::int64_t whole_argument(std::string_view name, py::handle value, std::int64_t lo, std::int64_t hi) {
  if (py::isinstance<py::int_>(value) && !py::isinstance<py::bool_>(value)) {
    return parse_whole(name, value.attr("__str__")().cast<std::string>(), lo, hi);
  }
  if (PyFloat_Check(value.ptr())) {
    const double x = value.cast<double>();
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 9.2e18) {
      return check_whole(name, static_cast<std::int64_t>(x), lo, hi);
    }
  }
  throw error(std::string(name) + ": '" + argument_text(value) + "' is not a whole number from " + std::to_string(lo) +
              " to " + std::to_string(hi));
}

py::object high_precision_number(const std::string& decimal, int bits) {
  // Kept for the interpreter's life (never destroyed after it ends).
  static const py::object& mpmath = *new py::object([] {
    try {
      return py::object(py::module_::import("mpmath"));
    } catch (const py::error_already_set&) {
      return py::object(py::none());
    }
  }());
  if (mpmath.is_none()) return py::str(decimal);
  // The decimal has digits enough to round-trip the value: read at `bits` bits it is the value.
  const py::object context = mpmath.attr("workprec")(bits);
  context.attr("__enter__")();
  py::object x = mpmath.attr("mpf")(decimal);
  context.attr("__exit__")(py::none(), py::none(), py::none());
  return x;
}

std::pair<py::object, py::object> pair_argument(std::string_view name, py::handle value, std::string_view example) {
  if (!(py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) || py::len(value) != 2) {
    throw error(std::string(name) + " '" + argument_text(value) + "': expected two values, for example " +
                std::string(example));
  }
  const auto s = py::reinterpret_borrow<py::sequence>(value);
  return {s[0], s[1]};
}

void check_signals() {
  const py::gil_scoped_acquire hold;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::object name_column(const std::vector<std::string_view>& names, const std::vector<py::ssize_t>& shape, bool scalar) {
  if (scalar) return py::str(std::string(names.front()));
  constexpr std::size_t width = 12;  // "accumulation"
  py::array a(py::dtype("<U" + std::to_string(width)), shape);
  auto* cells = static_cast<char32_t*>(a.mutable_data());
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (std::size_t k = 0; k < width; ++k) cells[i * width + k] = k < names[i].size() ? char32_t(names[i][k]) : U'\0';
  }
  return a;
}

py::object event_column(const std::vector<event>& events, const std::vector<py::ssize_t>& shape, bool scalar) {
  std::vector<std::string_view> names;
  names.reserve(events.size());
  for (event e : events) names.push_back(to_string(e));
  return name_column(names, shape, scalar);
}

}  // namespace chatter::python
