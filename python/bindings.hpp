// The parts of the Python module `whipple` (module.cpp), each binding one layer of the
// library: the errors, the bicycles, the linear model, the parameters' uncertainties, the
// nonlinear model (equations of motion, linearization, steady turns), simulations and studies.
#pragma once

#include <pybind11/pybind11.h>

namespace whipple::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_bicycle(py::module_& m);
void bind_linear(py::module_& m);
void bind_uncertainty(py::module_& m);
void bind_nonlinear(py::module_& m);
void bind_simulation(py::module_& m);
void bind_study(py::module_& m);

}  // namespace whipple::python
