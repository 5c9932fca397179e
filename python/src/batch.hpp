#pragma once
// Arguments that are scalars or arrays, broadcast together and read into the real type, and
// results written back as numpy arrays of their shape (float64 for double, object arrays of
// mpmath.mpf beyond it) or as scalars where every input was one.
#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convert.hpp"

namespace chatter::python {

namespace py = pybind11;

template <real_number Real>
struct batch {
  std::vector<std::vector<Real>> values;  // one flat list per argument, all of the same length
  std::vector<py::ssize_t> shape;         // of the broadcast arguments
  bool scalar = true;                     // every argument was a scalar
  std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

// The arguments (name, value) as numpy sees them, their shape broadcast, and each element as Real.
// Errors: "NAME: ..." for an element that is not a real number, "A, B: shapes (..) and (..) do
// not broadcast" for shapes that do not fit.
template <real_number Real>
batch<Real> read_batch(const std::vector<std::pair<std::string_view, py::handle>>& arguments);

// The name of element i of an argument in messages: "w" for a scalar, "w[3]" (flat index) else.
std::string element_name(std::string_view name, bool scalar, std::size_t i);

// The states of a batch whose arguments are tau (values[0]) and w (values[1]): every tau finite,
// every w finite and >= 0; "tau[i]: 'nan' is not ..." or "w[i] 'x': w must be >= 0" otherwise.
// A message is formed only for a bad state: forming one costs more than a step of the map.
template <real_number Real>
void check_states(const batch<Real>& b) {
  const std::vector<Real>& taus = b.values[0];
  const std::vector<Real>& ws = b.values[1];
  const auto valid_w = [](const Real& v) { return is_finite(v) && !(v < Real(0)); };
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!is_finite(taus[i])) parse_option<Real>(element_name("tau", b.scalar, i), format_real(taus[i]));
    if (!valid_w(ws[i])) {
      check_argument<Real>(element_name("w", b.scalar, i), value_text(ws[i]), ws[i], valid_w, velocity_rule);
    }
  }
}

// A result column: shape `shape` (none: a scalar) of float64 or of mpmath.mpf.
template <real_number Real>
py::object real_column(const std::vector<Real>& values, const std::vector<py::ssize_t>& shape, bool scalar);

// An integer result column of that shape (a Python int where scalar).
inline py::object int_column(const std::vector<std::int64_t>& values, const std::vector<py::ssize_t>& shape,
                             bool scalar) {
  if (scalar) return py::int_(values.front());
  py::array_t<std::int64_t> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// A bool result column of that shape (a Python bool where scalar).
inline py::object bool_column(const std::vector<bool>& values, const std::vector<py::ssize_t>& shape, bool scalar) {
  if (scalar) return py::bool_(values.front());
  py::array_t<bool> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// A result column filled without the GIL: written in place into a float64 array of the given
// shape in double (no second copy), kept as Real beyond and converted at the end.
template <real_number Real>
class real_rows {
 public:
  explicit real_rows(const std::vector<py::ssize_t>& shape) : shape_(shape) {
    py::ssize_t n = 1;
    for (py::ssize_t extent : shape) n *= extent;
    if constexpr (std::is_same_v<Real, double>) {
      array_ = py::array_t<double>(shape);
      data_ = array_.mutable_data();
    } else {
      values_.resize(static_cast<std::size_t>(n));
    }
  }
  void set(std::size_t i, const Real& x) {
    if constexpr (std::is_same_v<Real, double>) {
      data_[i] = x;
    } else {
      values_[i] = x;
    }
  }
  // The column (its first element for a scalar result).
  py::object column(bool scalar) const {
    if constexpr (std::is_same_v<Real, double>) {
      if (scalar) return py::float_(data_[0]);
      return array_;
    } else {
      return real_column(values_, shape_, scalar);
    }
  }
  // The first `rows` rows of a one-dimensional column (a view of the array in double).
  py::object head(std::int64_t rows) const {
    if constexpr (std::is_same_v<Real, double>) {
      return array_[py::slice(0, static_cast<py::ssize_t>(rows), 1)];
    } else {
      const std::vector<Real> first(values_.begin(), values_.begin() + rows);
      return real_column(first, {static_cast<py::ssize_t>(rows)}, false);
    }
  }

 private:
  std::vector<py::ssize_t> shape_;
  py::array_t<double> array_;
  double* data_ = nullptr;
  std::vector<Real> values_;
};

// ------------------------------------------------------------------ implementation

namespace detail {
// numpy's view of one argument (an ndarray; object dtype for str and mixed values).
py::array as_array(std::string_view name, py::handle value);
std::vector<py::ssize_t> broadcast_shape(const std::vector<std::pair<std::string_view, py::array>>& arrays);
bool is_scalar_argument(py::handle value);
}  // namespace detail

template <real_number Real>
batch<Real> read_batch(const std::vector<std::pair<std::string_view, py::handle>>& arguments) {
  batch<Real> out;
  for (const auto& [name, value] : arguments) out.scalar = out.scalar && detail::is_scalar_argument(value);
  out.values.reserve(arguments.size());
  if (out.scalar) {
    for (const auto& [name, value] : arguments) out.values.push_back({real_argument<Real>(name, value)});
    return out;
  }
  std::vector<std::pair<std::string_view, py::array>> arrays;
  arrays.reserve(arguments.size());
  for (const auto& [name, value] : arguments) arrays.emplace_back(name, detail::as_array(name, value));
  out.shape = detail::broadcast_shape(arrays);
  const py::module_ np = py::module_::import("numpy");
  for (const auto& [name, array] : arrays) {
    const py::array flat = np.attr("ravel")(np.attr("broadcast_to")(array, py::tuple(py::cast(out.shape))));
    std::vector<Real> v;
    v.reserve(static_cast<std::size_t>(flat.size()));
    const char kind = flat.dtype().kind();
    if (std::is_same_v<Real, double> && (kind == 'f' || kind == 'i' || kind == 'u')) {
      const py::array_t<double> d = np.attr("ascontiguousarray")(flat, "float64");
      const double* p = d.data();
      for (py::ssize_t i = 0; i < d.size(); ++i) v.push_back(Real(p[i]));
    } else {
      for (py::handle element : flat) v.push_back(real_argument<Real>(name, element));
    }
    out.values.push_back(std::move(v));
  }
  return out;
}

template <real_number Real>
py::object real_column(const std::vector<Real>& values, const std::vector<py::ssize_t>& shape, bool scalar) {
  if (scalar) return to_python(values.front());
  if constexpr (std::is_same_v<Real, double>) {
    py::array_t<double> a(shape);
    std::copy(values.begin(), values.end(), a.mutable_data());
    return a;
  } else {
    py::array a(py::dtype("O"), shape);
    auto** cells = static_cast<PyObject**>(a.mutable_data());
    for (std::size_t i = 0; i < values.size(); ++i) {
      Py_XDECREF(cells[i]);
      cells[i] = to_python(values[i]).release().ptr();
    }
    return a;
  }
}

}  // namespace chatter::python
