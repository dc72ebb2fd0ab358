// The extension whipple._whipple, all of whose names the package `whipple` gives (python/whipple):
// the library with numpy arrays (docs/python.md).
#include "bindings.hpp"
#include "whipple/common/version.hpp"

PYBIND11_MODULE(_whipple, m) {
  using namespace whipple::python;
  m.doc() =
      "The Whipple bicycle model of Meijaard, Papadopoulos, Ruina and Schwab (2007): the linearized\n"
      "benchmark (matrices, state_space, eigen, critical_speeds), the parameters' uncertainties\n"
      "(speed_uncertainty, eigen_uncertainty, monte_carlo) and the nonlinear model (eom,\n"
      "linearize, turn, simulate), for any Bicycle; studies read with read_study and run with\n"
      "run_study. SI units throughout; angles in rad. Invalid input raises ValueError with the\n"
      "message of the whipple command; arguments of the wrong type or shape raise TypeError.";
  m.attr("__version__") = WHIPPLE_VERSION;
  bind_errors(m);
  bind_bicycle(m);
  bind_linear(m);
  bind_uncertainty(m);
  bind_nonlinear(m);
  bind_simulation(m);
  bind_study(m);
}
