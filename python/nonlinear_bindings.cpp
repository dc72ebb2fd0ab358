// The nonlinear model of a Bicycle at one state: the equations of motion, the numerical
// linearization about upright straight running, and the steady turns, as dicts (the
// documents of `whipple eom`, `linearize` and `turn` with --json), matrices as numpy arrays;
// the turns' dict a whipple.TurnSearch, which Jupyter shows as a table of the turns.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "html.hpp"
#include "python_json.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/nonlinear_json.hpp"
#include "whipple/output/stability_map_json.hpp"
#include "whipple/output/turn_families_json.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/stability_map.hpp"
#include "whipple/turns/turn_families.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple::python {
namespace {

/// The nonlinear model of `bicycle`, an error naming the bicycle as the command does.
WhippleModel nonlinear_model(const ParameterSet& bicycle) {
  try {
    return WhippleModel(bicycle.values);
  } catch (const NonlinearModelError& error) {
    throw NonlinearModelError(concat({bicycle.name, ": ", error.what()}));
  }
}

DifferentiationMethod method_of(const std::string& method) {
  if (method == "ad") return DifferentiationMethod::automatic;
  if (method == "fd") return DifferentiationMethod::finite_differences;
  throw py::value_error("method: '" + method + "' is not one of ad, fd");
}

HeldQuantity held_of(const std::string& held) {
  if (held == "torque") return HeldQuantity::steer_torque;
  if (held == "speed") return HeldQuantity::speed;
  throw py::value_error("held: '" + held + "' is not one of torque, speed");
}

template <int N>
Eigen::Matrix<double, N, 1> fixed_vector(py::handle value, std::string_view what) {
  const std::vector<double> numbers = numbers_argument(value, what, N);
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(numbers.data());
}

py::object eom(const ParameterSet& bicycle, py::handle coordinates, py::handle speeds) {
  const EomCoordinates<double> q =
      fixed_vector<7>(coordinates, "coordinates (x_P, y_P, psi, phi, delta, theta_R, theta_F)");
  const EomSpeeds<double> u = fixed_vector<3>(speeds, "speeds (phi_dot, delta_dot, theta_R_dot)");
  const WhippleModel model = nonlinear_model(bicycle);
  try {
    return to_python(output::eom_json(equations_of_motion(model, q, u)));
  } catch (const NoConfigurationError& error) {
    throw NoConfigurationError(concat({"coordinates: ", error.what()}));
  }
}

py::object linearize(const ParameterSet& bicycle, py::handle speeds, const std::string& method) {
  const std::vector<double> v = numbers_argument(speeds, "speeds");
  const DifferentiationMethod how = method_of(method);
  if (std::none_of(v.begin(), v.end(), [](double x) { return x != 0.0; }))
    throw py::value_error("speeds: give at least one nonzero speed (C1 and K2 multiply v and v^2)");
  nonlinear_model(bicycle);  // refuses a bicycle the model cannot represent, naming it
  validation::LinearizationCheck check;
  {
    py::gil_scoped_release release;
    check = validation::check_linearization(bicycle.values, v, how);
  }
  output::Json document = {{"bicycle", bicycle.name}, {"method", method}, {"speeds", v}};
  document.update(output::linearization_json(check));
  return to_python(document);
}

std::optional<double> optional_number(const std::optional<py::object>& value, std::string_view what) {
  if (!value) return std::nullopt;
  return number_argument(*value, what);
}

/// A number of a turn's document for a table cell: its shortest exact text ("none" for null).
std::string number_text(py::handle value) {
  return value.is_none() ? std::string("none") : format_short(value.cast<double>());
}

/// The eigenvalues of a turn's document, {"re", "im"} each, as "re+imi" joined by ", ".
std::string eigenvalues_text(py::handle eigenvalues) {
  std::string text;
  for (const py::handle z : eigenvalues) {
    const double im = z["im"].cast<double>();
    text +=
        concat({text.empty() ? "" : ", ", number_text(z["re"]), im < 0 ? "-" : "+", format_short(std::abs(im)), "i"});
  }
  return text;
}

/// How Jupyter shows the turns of `whipple.turn` (its document, `search`): what was given,
/// then one row per turn with its state, steer torque, eigenvalues and stability, or the
/// reason none was found.
std::string turns_html(const py::dict& search) {
  const std::string bicycle = py::str(search["bicycle"]).cast<std::string>();
  std::string given;
  for (const auto& [key, value] : search["given"].cast<py::dict>())
    given += concat({given.empty() ? "" : ", ", py::str(key).cast<std::string>(), " = ", number_text(value)});
  std::vector<std::vector<std::string>> rows;
  for (const py::handle t : search["turns"]) {
    rows.push_back({number_text(t["phi"]), number_text(t["delta"]), number_text(t["theta_B"]), number_text(t["v"]),
                    number_text(t["psi_dot"]), number_text(t["radius"]), number_text(t["T_delta"]),
                    eigenvalues_text(t["eigenvalues"]), t["stable"].cast<bool>() ? "stable" : "unstable"});
  }
  std::string out = concat({"<div class=\"whipple-turns\">",
                            html_table(concat({"Steady turns of ", bicycle, " (", given, ")"}),
                                       {"phi [rad]", "delta [rad]", "theta_B [rad]", "v [m/s]", "psi_dot [rad/s]",
                                        "radius [m]", "T_delta [N m]", "eigenvalues [1/s]", "stability"},
                                       rows)});
  const std::string reason = py::str(search["no_turn_reason"]).cast<std::string>();  // "" where turns were found
  if (!reason.empty()) out += concat({"<p>", html_text(reason), "</p>"});
  return out + "</div>";
}

std::string turns_repr(const py::dict& search) {
  std::size_t stable = 0;
  for (const py::handle t : search["turns"]) stable += t["stable"].cast<bool>() ? 1 : 0;
  return concat({"<whipple.TurnSearch ", py::repr(search["bicycle"]).cast<std::string>(), ": ",
                 std::to_string(py::len(search["turns"])), " turns, ", std::to_string(stable), " stable>"});
}

/// whipple.TurnSearch: a dict (the document of `whipple turn --json`, so every use of a dict
/// works) with _repr_html_ and a one-line repr.
/// The class, kept for the module's life (a reference owned by the module's dict too).
py::handle turn_search_class;

py::object turn_search_type(py::module_& m) {
  const py::module_ builtins = py::module_::import("builtins");
  py::dict namespace_;
  namespace_["__module__"] = m.attr("__name__");
  namespace_["__doc__"] =
      "The steady turns of whipple.turn: the dict of `whipple turn --json`, shown in Jupyter as a table of "
      "the turns (state, steer torque, eigenvalues, stability).";
  py::object search = builtins.attr("type")("TurnSearch", py::make_tuple(builtins.attr("dict")), namespace_);
  search.attr("_repr_html_") = py::cpp_function(&turns_html, py::name("_repr_html_"), py::is_method(search),
                                                "the turns as an HTML table: how Jupyter shows them");
  search.attr("__repr__") = py::cpp_function(&turns_repr, py::name("__repr__"), py::is_method(search));
  m.attr("TurnSearch") = search;
  return search;
}

py::object turn(const ParameterSet& bicycle, const std::optional<py::object>& lean,
                const std::optional<py::object>& steer, const std::optional<py::object>& speed,
                const std::optional<py::object>& steer_torque, const std::string& method, const std::string& held) {
  const TurnRequest request{optional_number(lean, "lean"), optional_number(steer, "steer"),
                            optional_number(speed, "speed"), optional_number(steer_torque, "steer_torque")};
  const DifferentiationMethod how = method_of(method);
  const HeldQuantity holding = held_of(held);
  const WhippleModel model = nonlinear_model(bicycle);
  TurnSearch search;
  std::vector<SpeedHeldStability> speed_held;
  {
    py::gil_scoped_release release;
    search = find_turns(model, request, how);
    if (holding == HeldQuantity::speed) {
      for (const SteadyTurn& t : search.turns) speed_held.push_back(speed_held_stability(model, t, how));
    }
  }
  return turn_search_class(to_python(output::turn_search_json(bicycle.name, how, request, search, speed_held)));
}

/// A (min, max, step) triple of numbers as a map's axis.
MapAxis axis_of(const py::object& range, const char* what) {
  const std::vector<double> values = numbers_argument(range, concat({what, " (min, max, step)"}), 3);
  return {values[0], values[1], values[2]};
}

py::dict stability_map_of(const ParameterSet& bicycle, const std::string& held, const std::optional<py::object>& speed,
                          const std::optional<py::object>& lean, const std::string& method) {
  StabilityMapOptions options;
  options.held = held_of(held);
  options.method = method_of(method);
  if (speed) options.speed = axis_of(*speed, "speed");
  if (lean) options.lean = axis_of(*lean, "lean");
  const WhippleModel model = nonlinear_model(bicycle);
  StabilityMap map;
  {
    py::gil_scoped_release release;
    map = stability_map(model, options);
  }
  return to_python(output::stability_map_json(bicycle.name, map, {}));
}

/// The families of `whipple turns --hands-free` (no speed) or `--speed V`, as its document.
py::dict turns_of(const ParameterSet& bicycle, const std::optional<py::object>& speed,
                  const std::optional<py::object>& step, const std::optional<py::object>& max_speed) {
  FamilyOptions options;
  options.speed = optional_number(speed, "speed");
  if (options.speed && max_speed) {
    throw py::value_error("turns: max_speed limits the speed of hands-free turns; at a speed every turn has it");
  }
  if (step) options.step = number_argument(*step, "step");
  if (max_speed) options.max_speed = number_argument(*max_speed, "max_speed");
  const WhippleModel model = nonlinear_model(bicycle);
  std::vector<TurnFamily> families;
  {
    py::gil_scoped_release release;
    families = trace_turn_families(model, options);
  }
  return to_python(output::turn_families_json(bicycle.name, options, families, {}));
}

}  // namespace

void bind_nonlinear(py::module_& m) {
  turn_search_class = turn_search_type(m).release();
  m.def("eom", &eom, py::arg("bicycle"), py::arg("coordinates"), py::arg("speeds"),
        "The nonlinear equations of motion at one state, as `whipple eom --json`: from the seven\n"
        "coordinates (x_P [m], y_P [m], psi, phi, delta, theta_R, theta_F [rad]) and the three\n"
        "independent speeds (phi_dot, delta_dot, theta_R_dot [rad/s]; forward: theta_R_dot = -v/rR),\n"
        "the pitch theta_B [rad] that keeps the front wheel on the ground, all eight rates and\n"
        "accelerations by coordinate name, and the contact forces [N] in each wheel's heading frame.");
  m.def("linearize", &linearize, py::arg("bicycle"), py::arg("speeds"), py::arg("method") = "ad",
        "The nonlinear model linearized numerically about upright straight running at each of `speeds`\n"
        "[m/s] (one nonzero at least), by automatic differentiation (method='ad') or central differences\n"
        "with Richardson extrapolation ('fd'), as one method of `whipple linearize --json`: A (n, 4, 4) and\n"
        "B (n, 4, 2) at each speed, M, C1, K0, K2 of (5.3) fitted over the speeds, the digits agreeing\n"
        "with Appendix A, the fit's residual and the largest coupling to the ignorable coordinates.");
  m.def("turn", &turn, py::arg("bicycle"), py::kw_only(), py::arg("lean") = py::none(), py::arg("steer") = py::none(),
        py::arg("speed") = py::none(), py::arg("steer_torque") = py::none(), py::arg("method") = "ad",
        py::arg("held") = "torque",
        "The steady turns fixed by two of lean [rad], steer [rad], speed [m/s] and steer_torque [N m]\n"
        "(lean or steer among them), as `whipple turn --json`: every turn found, each with its pitch,\n"
        "rates, radius [m] (inf for straight running), steer torque, contact forces, the eigenvalues\n"
        "of the linearization about it (by method 'ad' or 'fd') and whether it is stable; or none and\n"
        "'no_turn_reason'; a whipple.TurnSearch, a dict that Jupyter shows as a table of the turns.\n"
        "held='speed': the eigenvalues with the rear-wheel rate held by the drive torque T_thetaR\n"
        "(four states, no family eigenvalue), as `whipple turn --held speed --json`.");
  m.def("stability_map", &stability_map_of, py::arg("bicycle"), py::kw_only(), py::arg("held") = "torque",
        py::arg("speed") = py::none(), py::arg("lean") = py::none(), py::arg("method") = "ad",
        "Where the steady turns continuing upright straight running are stable over speed [m/s] and\n"
        "lean [rad], each a (min, max, step) triple (defaults those of the command), with the steer\n"
        "torque (held='torque') or the speed ('speed') held, as `whipple turns --stability-map --json`:\n"
        "'grid', 'boundaries' ({'kind': 'hopf' | 'real', 'points'}), 'meeting_points',\n"
        "'largest_stable_lean'.");
  m.def("turns", &turns_of, py::arg("bicycle"), py::kw_only(), py::arg("speed") = py::none(),
        py::arg("step") = py::none(), py::arg("max_speed") = py::none(),
        "The families of steady turns traced by continuation, as `whipple turns --json`: hands-free\n"
        "(steer torque 0, each turn at the speed it needs, up to max_speed [m/s], default 20) without\n"
        "`speed`, or at forward speed `speed` [m/s] (each turn with the steer torque it needs); `step`\n"
        "[rad] between a family's points (default 0.01). 'families': each with its points, the ranges\n"
        "{'min', 'max'} of phi, delta and the varying quantity (v or T_delta), and its 'stable_parts'.");
}

}  // namespace whipple::python
