// The extension module chatter._chatter; the package chatter (__init__.py) re-exports it.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "chatter/error.hpp"
#include "convert.hpp"

namespace chatter::python {

precision_choice precision_argument(const pybind11::handle& value, precision_forms forms) {
  // parse_precision names no argument here, so that the message reads as the CLI shows it.
  try {
    return parse_precision("", argument_text(value), forms);
  } catch (const error& e) {
    throw error(std::string("precision:") + e.what());
  }
}

}  // namespace chatter::python

PYBIND11_MODULE(_chatter, m) {
  m.doc() =
      "The exact impact maps of the harmonically excited bouncing ball (P and P^-1), their orbits and the "
      "analyses of chattering.";
  // A broken contract (bad argument) is a ValueError with the CLI's message. (pybind11 takes the
  // translator as void(*)(std::exception_ptr): the pointer by value.)
  pybind11::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const chatter::error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  chatter::python::bind_map(m);
  chatter::python::bind_orbit(m);
  chatter::python::bind_threshold(m);
  chatter::python::bind_return_number(m);
  chatter::python::bind_lambda(m);
  chatter::python::bind_simulate(m);
  chatter::python::bind_bifurcation(m);
  chatter::python::bind_periodic(m);
  chatter::python::bind_manifold(m);
  chatter::python::bind_discontinuity(m);
  chatter::python::bind_icr(m);
}
