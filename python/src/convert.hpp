#pragma once
// Python values into the library's real types and back. Arguments are read as the command line
// reads its options: a str is a decimal parsed at the computation's precision, a float is its
// exact double, an int its exact decimal, and every error is the CLI's message with the
// keyword's name for the option's. Results beyond double come back as mpmath.mpf at the type's
// precision (decimal strings where mpmath is not installed), never rounded to float.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "chatter/chatter.hpp"
#include "chatter/io/argument_text.hpp"
#include "chatter/io/real_text.hpp"

namespace chatter::python {

namespace py = pybind11;

// The value as the user wrote it: a str itself, any other value's repr.
std::string argument_text(py::handle value);

// A real argument (see the top of the file); NaN and infinities get parse_real's message.
template <real_number Real>
Real real_argument(std::string_view name, py::handle value) {
  if (py::isinstance<py::str>(value)) return parse_option<Real>(name, value.cast<std::string>());
  if (PyObject_HasAttrString(value.ptr(), "_mpf_")) {
    // mpmath's exact binary value (-1)^sign man 2^exp, never through float.
    const py::tuple t = value.attr("_mpf_");
    const auto man = t[1].cast<py::int_>();
    const auto exponent = t[2].cast<long long>();
    if ((man.equal(py::int_(0)) && exponent != 0) || std::abs(exponent) > (1LL << 30)) {
      return parse_option<Real>(name, argument_text(value));  // inf, nan: throws parse_real's message
    }
    using std::ldexp;
    Real x = ldexp(parse_option<Real>(name, man.attr("__str__")().cast<std::string>()), static_cast<int>(exponent));
    return t[0].cast<int>() != 0 ? Real(-x) : x;
  }
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::int_>(value) || PyFloat_Check(value.ptr()) ||
                                            PyObject_HasAttrString(value.ptr(), "__float__"))) {
    throw error(std::string(name) + ": '" + argument_text(value) + "' is not a number or a decimal string");
  }
  if (py::isinstance<py::int_>(value)) return parse_option<Real>(name, value.attr("__str__")().cast<std::string>());
  const double x = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  if (!std::isfinite(x)) return parse_option<Real>(name, argument_text(value));  // throws
  return Real(x);
}

// A real argument that must satisfy a rule: "NAME 'TEXT': RULE" otherwise.
template <real_number Real, class Rule>
Real checked_argument(std::string_view name, py::handle value, Rule&& valid, std::string_view rule) {
  return check_argument<Real>(name, argument_text(value), real_argument<Real>(name, value), valid, rule);
}

// kappa and r, each by its rule.
template <real_number Real>
parameters<Real> parameter_arguments(py::handle kappa, py::handle r) {
  return parameters<Real>(
      checked_argument<Real>("kappa", kappa, parameters<Real>::valid_kappa, parameters<Real>::kappa_rule),
      checked_argument<Real>("r", r, parameters<Real>::valid_r, parameters<Real>::r_rule));
}

// Two values given as a tuple or list (A, B); "NAME 'TEXT': expected two values ..." otherwise.
std::pair<py::object, py::object> pair_argument(std::string_view name, py::handle value, std::string_view example);

// A whole-number argument from lo to hi (an int, or a float with an integral value such as 1e6).
std::int64_t whole_argument(std::string_view name, py::handle value, std::int64_t lo, std::int64_t hi);

// An mpmath.mpf of `bits` bits from a decimal that round-trips the value, or the decimal itself
// where mpmath is missing.
py::object high_precision_number(const std::string& decimal, int bits);

template <real_number Real>
py::object to_python(const Real& x) {
  if constexpr (std::is_same_v<Real, double>) {
    return py::float_(x);
  } else {
    return high_precision_number(format_real(x), precision_bits<Real>());
  }
}

// A value in an error message: a float as Python writes it, beyond double its decimal.
template <real_number Real>
std::string value_text(const Real& x) {
  if constexpr (std::is_same_v<Real, double>) {
    return argument_text(py::float_(x));
  } else {
    return format_real(x);
  }
}

// Called every so many steps from a loop that runs without the GIL: takes it for a moment and
// raises KeyboardInterrupt (or what a signal handler raised) where Ctrl-C was pressed.
void check_signals();
inline constexpr std::int64_t signal_check_interval = 1 << 16;

// Short names (at most 12 characters) as a numpy array of fixed-width strings (dtype <U12) of the
// given shape, or a str; event names the same way.
py::object name_column(const std::vector<std::string_view>& names, const std::vector<py::ssize_t>& shape, bool scalar);
py::object event_column(const std::vector<event>& events, const std::vector<py::ssize_t>& shape, bool scalar);

}  // namespace chatter::python
