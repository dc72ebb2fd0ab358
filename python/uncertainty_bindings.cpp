// The parameters' uncertainties propagated to the critical speeds and the eigenvalues, first
// order and Monte Carlo, as dicts (the documents of `whipple speeds` and `eigen` with
// --uncertainty or --samples, and --json).
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "arrays.hpp"
#include "bindings.hpp"
#include "python_error.hpp"
#include "python_json.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/output/uncertainty_json.hpp"

namespace whipple::python {
namespace {

py::object speed_uncertainty(const ParameterSet& bicycle) {
  uncertainty::CriticalSpeedUncertainty speeds;
  {
    py::gil_scoped_release release;
    speeds = uncertainty::critical_speed_uncertainty(bicycle);
  }
  return to_python(output::speed_uncertainty_json(bicycle.name, speeds));
}

py::object eigen_uncertainty(const ParameterSet& bicycle, py::handle speeds) {
  const std::vector<double> v = numbers_argument(speeds, "speeds");
  std::vector<uncertainty::EigenUncertaintyAnalysis> sweep;
  {
    py::gil_scoped_release release;
    sweep = uncertainty::eigen_uncertainty(bicycle, v);
  }
  return to_python(output::eigen_uncertainty_json(bicycle.name, sweep));
}

py::object monte_carlo(const ParameterSet& bicycle, py::handle samples, py::handle seed, py::handle threads,
                       const py::object& speeds, bool accept_measured_inertia) {
  // The command's ranges for --samples, --seed and --threads; the library adds its own rules.
  uncertainty::MonteCarloOptions options;
  options.samples = static_cast<long>(integer_argument(samples, "samples", 2, 100000000));
  options.seed = unsigned_argument(seed, "seed", std::numeric_limits<std::uint64_t>::max());
  options.threads = static_cast<int>(integer_argument(threads, "threads", 1, 1024));
  if (!speeds.is_none()) options.speeds = numbers_argument(speeds, "speeds");
  options.validation.accept_measured_inertia = accept_measured_inertia;
  const auto error = std::make_shared<PythonError>();
  options.interrupt = InterruptPoll{error};
  output::Json document;  // with the nominal speeds and sweep, computed without the GIL too
  try {
    py::gil_scoped_release release;
    document = output::monte_carlo_json(bicycle, options, uncertainty::monte_carlo(bicycle, options));
  } catch (...) {
    error->raise();  // a Ctrl-C kept by the poll comes first: KeyboardInterrupt
    throw;
  }
  return to_python(document);
}

}  // namespace

void bind_uncertainty(py::module_& m) {
  m.def("speed_uncertainty", &speed_uncertainty, py::arg("bicycle"),
        "The critical speeds with their first-order standard uncertainties from the parameters'\n"
        "(the +/- of a measured file), as `whipple speeds --uncertainty --json`: {'bicycle', 'method',\n"
        "'v_d', 'v_w', 'v_c', 'lambda_d', 'omega_w'}, each {'value', 'sigma'} [m/s, 1/s], and\n"
        "'self_stable_range', [v_w, v_c] as two such dicts; None where absent.");
  m.def("eigen_uncertainty", &eigen_uncertainty, py::arg("bicycle"), py::arg("speeds"),
        "The eigenvalues at each forward speed of `speeds` [m/s] (a number or a 1-D array) with the\n"
        "first-order standard uncertainties of their real and imaginary parts, as\n"
        "`whipple eigen --uncertainty --json`: {'bicycle', 'method', 'speeds', 'eigenvalues'}, four\n"
        "slots per speed in the order of eigen(), each {'re': {'value', 'sigma'}, 'im': {...}, 'mode'};\n"
        "sigma inf (the command's null) at a double root, where no first-order expansion exists.");
  m.def("monte_carlo", &monte_carlo, py::arg("bicycle"), py::arg("samples"), py::kw_only(), py::arg("seed") = 1,
        py::arg("threads") = 1, py::arg("speeds") = py::none(), py::arg("accept_measured_inertia") = false,
        "Monte Carlo propagation: `samples` Gaussian parameter sets drawn around the bicycle's\n"
        "values with its sigmas, the impossible ones rejected and counted, as\n"
        "`whipple speeds --samples N --seed S --json` (and `whipple eigen ... --samples` with\n"
        "`speeds` [m/s]): mean, standard deviation and 95 % interval of v_d, v_w, v_c and of the\n"
        "eigenvalues at `speeds`. samples in [2, 1e8] (times 1 + the speeds at most 4e6), seed in\n"
        "[0, 2^64 - 1]; the result does not depend on `threads` (1 to 1024, the GIL released; Ctrl-C\n"
        "raises KeyboardInterrupt).\n"
        "accept_measured_inertia=True lets drawn sets break the triangle inequality of the inertias\n"
        "as the bicycle may.");
}

}  // namespace whipple::python
