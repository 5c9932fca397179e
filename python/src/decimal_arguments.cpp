#include "decimal_arguments.hpp"

#include <pybind11/numpy.h>

#include "batch.hpp"
#include "chatter/io/decimal_text.hpp"
#include "convert.hpp"

namespace chatter::python {
namespace {

// (-1)^negative man 2^exponent (man >= 0) as an exact decimal: man 5^k / 10^k for 2^-k.
std::string exact_decimal(bool negative, const py::int_& man, long long exponent) {
  std::string digits;
  if (exponent >= 0) {
    digits = py::str(man.attr("__lshift__")(exponent)).cast<std::string>();
  } else {
    const auto k = static_cast<std::size_t>(-exponent);
    digits = py::str(man.attr("__mul__")(py::int_(5).attr("__pow__")(-exponent))).cast<std::string>();
    if (digits.size() <= k) digits.insert(0, k + 1 - digits.size(), '0');
    digits.insert(digits.size() - k, ".");
    while (digits.back() == '0') digits.pop_back();  // an mpf's mantissa may be even
    if (digits.back() == '.') digits.pop_back();
  }
  return (negative && digits != "0" ? "-" : "") + digits;
}

// A binary value needs about as many decimal digits as its exponent; beyond this it is no
// parameter of a run (double's range ends far below).
constexpr long long max_binary_exponent = 1 << 16;

}  // namespace

std::string decimal_argument(std::string_view name, py::handle value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::array>(value) && py::array::ensure(value).ndim() == 0) {
    return decimal_argument(name, value.attr("item")());  // a 0-d array: its element
  }
  if (PyObject_HasAttrString(value.ptr(), "_mpf_")) {
    const py::tuple t = value.attr("_mpf_");
    const auto man = t[1].cast<py::int_>();
    const auto exponent = t[2].cast<long long>();
    if ((man.equal(py::int_(0)) && exponent != 0) || std::abs(exponent) > max_binary_exponent) {
      return argument_text(value);  // inf, nan or out of range: the parse gives the message
    }
    return exact_decimal(t[0].cast<int>() != 0, man, exponent);
  }
  if (py::isinstance<py::bool_>(value)) {
    throw error(std::string(name) + ": '" + argument_text(value) + "' is not a number or a decimal string");
  }
  if (PyFloat_Check(value.ptr()) == 0 && PyIndex_Check(value.ptr()) != 0) {
    PyObject* whole = PyNumber_Index(value.ptr());
    if (whole != nullptr) return py::str(py::reinterpret_steal<py::object>(whole)).cast<std::string>();
    PyErr_Clear();  // no integer after all: read as a float below
  }
  if (PyFloat_Check(value.ptr()) == 0 && !PyObject_HasAttrString(value.ptr(), "__float__")) {
    throw error(std::string(name) + ": '" + argument_text(value) + "' is not a number or a decimal string");
  }
  const py::float_ x(py::reinterpret_borrow<py::object>(value));
  if (!std::isfinite(x.cast<double>())) return argument_text(x);  // 'nan', 'inf': the parse gives the message
  const py::tuple ratio = x.attr("as_integer_ratio")();
  const auto numerator = ratio[0].cast<py::int_>();
  const auto denominator = ratio[1].cast<py::int_>();  // a power of two
  const auto k = denominator.attr("bit_length")().cast<long long>() - 1;
  return exact_decimal(x.cast<double>() < 0, numerator.attr("__abs__")(), -k);
}

decimal_batch read_decimal_batch(std::string_view name, py::handle value) {
  decimal_batch out;
  if (detail::is_scalar_argument(value)) {
    out.texts.push_back(decimal_argument(name, value));
    return out;
  }
  const py::array a = detail::as_array(name, value);
  out.scalar = false;
  out.shape.assign(a.shape(), a.shape() + a.ndim());
  const py::object flat = py::module_::import("numpy").attr("ravel")(a);
  std::size_t i = 0;
  for (py::handle element : flat) out.texts.push_back(decimal_argument(element_name(name, false, i++), element));
  return out;
}

py::object text_column(const std::vector<std::string>& texts, const std::vector<py::ssize_t>& shape, bool scalar) {
  if (scalar) return py::str(texts.front());
  py::array a(py::dtype("O"), shape);
  auto** cells = static_cast<PyObject**>(a.mutable_data());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    Py_XDECREF(cells[i]);
    cells[i] = py::str(texts[i]).release().ptr();
  }
  return a;
}

int max_digits_argument(py::handle value, bool proven) {
  if (value.is_none()) return default_ladder_digits;
  const auto digits = static_cast<int>(whole_argument("max_digits", value, min_ladder_digits, max_ladder_digits));
  if (!proven) throw error("max_digits: " + ladder_limit_rule("precision"));
  return digits;
}

}  // namespace chatter::python
