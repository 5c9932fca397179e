#pragma once
// The parts of the module, one function each (module.cpp calls them in order).
#include <pybind11/pybind11.h>

#include "chatter/io/precision_text.hpp"

namespace chatter::python {

void bind_map(pybind11::module_& m);
void bind_orbit(pybind11::module_& m);
void bind_threshold(pybind11::module_& m);
void bind_return_number(pybind11::module_& m);
void bind_lambda(pybind11::module_& m);
void bind_simulate(pybind11::module_& m);
void bind_bifurcation(pybind11::module_& m);
void bind_periodic(pybind11::module_& m);
void bind_manifold(pybind11::module_& m);
void bind_discontinuity(pybind11::module_& m);
void bind_icr(pybind11::module_& m);

// The precision keyword: the names of the CLI's --precision (forms: where mpfr:D and auto apply).
precision_choice precision_argument(const pybind11::handle& value, precision_forms forms = {});

}  // namespace chatter::python
