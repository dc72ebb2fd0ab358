// The linearized model (5.3) of a Bicycle: matrices, state space, eigenvalues with modes and
// the critical speeds, transfer functions and mode shapes, as numpy arrays and dicts (the
// documents of `whipple matrices`, `eigen`, `speeds`, `bode`, `modes` with --json).
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "python_json.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/output/bode_json.hpp"
#include "whipple/output/linear_json.hpp"
#include "whipple/output/modes_json.hpp"

namespace whipple::python {
namespace {

py::object matrices(const ParameterSet& bicycle) {
  return to_python(output::matrices_json(linear_model(bicycle.values)));
}

py::tuple state_space(const ParameterSet& bicycle, py::handle v) {
  const double speed = number_argument(v, "v");
  const LinearModel model = linear_model(bicycle.values);
  return py::make_tuple(to_numpy(state_matrix(model, speed, bicycle.values.g)), to_numpy(input_matrix(model)));
}

py::tuple eigen(const ParameterSet& bicycle, py::handle speeds) {
  const std::vector<double> v = numbers_argument(speeds, "speeds");
  const LinearModel model = linear_model(bicycle.values);
  std::vector<EigenAnalysis> sweep;
  {
    py::gil_scoped_release release;
    sweep = eigen_sweep(model, v, bicycle.values.g);
  }
  py::array_t<std::complex<double>> values({static_cast<py::ssize_t>(sweep.size()), py::ssize_t{4}});
  auto view = values.mutable_unchecked<2>();
  py::list modes;
  for (std::size_t i = 0; i < sweep.size(); ++i) {
    py::list row;
    for (std::size_t k = 0; k < 4; ++k) {
      view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = sweep[i].pairs[k].value;
      row.append(std::string(to_string(sweep[i].pairs[k].mode)));
    }
    modes.append(row);
  }
  return py::make_tuple(values, modes);
}

py::object bode(const ParameterSet& bicycle, py::handle speeds, const std::string& input, const std::string& output,
                py::handle frequencies) {
  const std::vector<double> v = numbers_argument(speeds, "speeds");
  const std::vector<double> omega =
      frequencies.is_none() ? default_bode_frequencies() : numbers_argument(frequencies, "frequencies");
  check_frequencies(omega, "frequencies");
  const std::optional<TorqueInput> from = torque_input_from(input);
  if (!from) throw py::value_error("input: '" + input + "' is not T_phi or T_delta");
  const std::optional<ResponseOutput> to = response_output_from(output);
  if (!to) throw py::value_error("output: '" + output + "' is not phi, delta, phi_dot or delta_dot");
  const LinearModel model = linear_model(bicycle.values);
  std::vector<BodeAnalysis> analyses;
  for (double speed : v) analyses.push_back(bode_analysis(model, speed, bicycle.values.g, *from, *to, omega));
  return to_python(output::bode_json(bicycle.name, *from, *to, omega, analyses));
}

py::object modes(const ParameterSet& bicycle, py::handle speeds) {
  const std::vector<double> v = numbers_argument(speeds, "speeds");
  std::vector<EigenAnalysis> sweep;
  {
    py::gil_scoped_release release;
    sweep = eigen_sweep(linear_model(bicycle.values), v, bicycle.values.g);
  }
  return to_python(output::modes_json(bicycle.name, sweep));
}

py::object critical_speeds_of(const ParameterSet& bicycle) {
  return to_python(output::speeds_json(bicycle.name, critical_speeds(linear_model(bicycle.values), bicycle.values.g)));
}

}  // namespace

void bind_linear(py::module_& m) {
  m.def("matrices", &matrices, py::arg("bicycle"),
        "M [kg m^2], C1 [kg m], K0 [kg m], K2 [kg] of the linearized equations (5.3),\n"
        "M q'' + v C1 q' + [g K0 + v^2 K2] q = f, q = (phi, delta), from Appendix A: a dict of 2x2 arrays.");
  m.def("state_space", &state_space, py::arg("bicycle"), py::arg("v"),
        "(A, B) of x' = A x + B u at forward speed v [m/s], x = (phi, delta, phi_dot, delta_dot),\n"
        "u = (T_phi, T_delta) [N m]: A 4x4 [1/s, 1/s^2], B 4x2 [1/(kg m^2)].");
  m.def("eigen", &eigen, py::arg("bicycle"), py::arg("speeds"),
        "(values, modes) at each forward speed of `speeds` [m/s] (a number or a 1-D array): values a\n"
        "complex array of shape (n, 4) [1/s] whose columns follow each root continuously in v (the\n"
        "order of `whipple eigen`), modes the n lists of their names ('weave', 'capsize', 'castering').");
  m.def("bode", &bode, py::arg("bicycle"), py::arg("speeds"), py::arg("input") = "T_delta", py::arg("output") = "phi",
        py::arg("frequencies") = py::none(),
        "The transfer function of (5.3) from `input` ('T_phi', 'T_delta') to `output` ('phi', 'delta',\n"
        "'phi_dot', 'delta_dot') at each of `speeds` [m/s], as `whipple bode --json`: {'bicycle', 'input',\n"
        "'output', 'speeds', 'frequencies', 'magnitude_db', 'phase_deg', 'numerator', 'denominator',\n"
        "'zeros', 'poles'}; coefficients from the highest power of s; `frequencies` [rad/s] positive and\n"
        "increasing (default: 200 log-spaced from 0.1 to 100, the command's).");
  m.def("modes", &modes, py::arg("bicycle"), py::arg("speeds"),
        "The mode shapes at each of `speeds` [m/s], as `whipple modes --json`: {'bicycle', 'speeds',\n"
        "'modes'}, per speed four {'mode', 'eigenvalue', 'phi', 'delta', 'steer_magnitude',\n"
        "'steer_phase_deg'} in `eigen`'s slot order, the eigenvector scaled to phi = 1.");
  m.def("critical_speeds", &critical_speeds_of, py::arg("bicycle"),
        "{'bicycle', 'v_d', 'v_w', 'v_c', 'self_stable_range'} [m/s], as `whipple speeds --json`: v_d where\n"
        "the weave appears, v_w where it turns stable, v_c where the capsize root crosses 0; None where\n"
        "the bicycle has no such speed; the self-stable range (v_w, v_c) as an array, or None.");
}

}  // namespace whipple::python
