// whipple.simulate: a run of the nonlinear bicycle (whipple/simulation/simulation.hpp) with the
// GIL released, Ctrl-C honoured at every output sample, torques given as constants, by a
// table (the rules of `whipple simulate --inputs`) or by a Python function of (t, q, u); the
// result's columns those of `simulate --csv`, its summary that of `simulate --json`, its
// animation page that of `simulate --animation` (to_html, and with the summary _repr_html_ for
// Jupyter).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "html.hpp"
#include "python_error.hpp"
#include "python_json.hpp"
#include "whipple/animation/animation_page.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/nonlinear_json.hpp"
#include "whipple/output/trajectory_columns.hpp"
#include "whipple/simulation/input_table.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::python {
namespace {

/// A Python function inputs(t, q, u) -> (T_phi, T_delta, T_thetaR), called once per state
/// (the three torques' functions share the call).
struct PythonInputs {
  py::object function;
  std::shared_ptr<PythonError> error;
  bool evaluated = false;
  double t{};
  Vector8<double> q, u;
  std::array<double, kInputColumnCount> torques{};

  double at(int column, double time, const Vector8<double>& q_now, const Vector8<double>& u_now) {
    if (!evaluated || time != t || q_now != q || u_now != u) {
      // The interpreter of a daemon thread's run may be gone: no GIL to take.
      if (_Py_IsFinalizing()) throw std::runtime_error("the Python interpreter is shutting down");
      py::gil_scoped_acquire acquire;
      if (error->kept()) throw std::runtime_error("the inputs function raised");  // stop calling it
      try {
        const std::vector<double> values =
            numbers_argument(function(time, vector_to_numpy(q_now), vector_to_numpy(u_now)), "inputs(t, q, u)", 3);
        std::copy(values.begin(), values.end(), torques.begin());
      } catch (py::error_already_set& e) {
        e.restore();
        error->keep();
        throw std::runtime_error("the inputs function raised");
      } catch (py::builtin_exception& e) {
        e.set_error();
        error->keep();
        throw std::runtime_error("the inputs function returned no three torques");
      }
      evaluated = true;
      t = time;
      q = q_now;
      u = u_now;
    }
    return torques[column];
  }
};

/// The table of `value`: a dict of 1-D arrays by column name (t, T_delta, T_phi, T_thetaR, in
/// any order), or
/// a 2-D array whose columns are t, T_delta and optionally T_phi, T_thetaR. Written as the CSV
/// text `whipple simulate --inputs` reads and parsed by its reader: the same rules, "inputs"
/// as the source (line 2 is the first row).
InputTable table_of(py::handle value) {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  if (py::isinstance<py::dict>(value)) {
    const py::dict table = value.cast<py::dict>();
    for (const auto& [key, column] : table) {
      if (!py::isinstance<py::str>(key)) throw py::type_error("inputs: a column name is not a str");
      const std::string name = key.cast<std::string>();
      // A name the CSV text cannot carry; any other the reader judges.
      if (name.find_first_of(",\r\n") != std::string::npos)
        throw py::value_error(
            concat({"inputs: ", py::repr(key).cast<std::string>(), " is not a column (t, T_delta, T_phi, T_thetaR)"}));
      // t first, as the reader wants it: a dict's order is not a table's
      const auto at = name == "t" ? names.begin() : names.end();
      columns.insert(columns.begin() + (at - names.begin()), numbers_argument(column, concat({"inputs[", name, "]"})));
      names.insert(at, name);
    }
    for (std::size_t c = 1; c < columns.size(); ++c)
      if (columns[c].size() != columns.front().size())
        throw py::type_error(concat({"inputs: column ", names[c], " has ", std::to_string(columns[c].size()),
                                     " values, column ", names.front(), " ", std::to_string(columns.front().size())}));
  } else {
    auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!array) {
      PyErr_Clear();
      throw py::type_error("inputs: expected a function, a dict of columns or a 2-D array of numbers");
    }
    if (array.ndim() != 2 || array.shape(1) < 2 || array.shape(1) > 4)
      throw py::type_error("inputs: a 2-D array has 2 to 4 columns: t, T_delta, then T_phi, T_thetaR");
    const char* order[] = {"t", "T_delta", "T_phi", "T_thetaR"};
    auto view = array.unchecked<2>();
    for (py::ssize_t c = 0; c < array.shape(1); ++c) {
      names.emplace_back(order[c]);
      columns.emplace_back();
      for (py::ssize_t r = 0; r < array.shape(0); ++r) columns.back().push_back(view(r, c));
    }
  }
  std::string text;
  for (std::size_t c = 0; c < names.size(); ++c) text += concat({c ? "," : "", names[c]});
  text += '\n';
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < names.size(); ++c) text += concat({c ? "," : "", format_exact(columns[c][r])});
    text += '\n';
  }
  return parse_input_table(text, "inputs");
}

/// The result of a run: the columns of `simulate --csv` as numpy arrays, their units, and the
/// summary of `simulate --json`.
struct Simulation {
  py::dict columns;
  py::dict units;
  py::dict summary;
  std::size_t samples{};
  SampleContent content = SampleContent::everything;  ///< what the samples hold (the columns' set)
  /// The run itself and its bicycle, for its animation page (whipple/animation/animation_page.hpp).
  std::shared_ptr<const SimulationResult> run;
  std::string bicycle;
  BicycleParameters parameters;
};

Simulation make_simulation(const std::string& bicycle, const BicycleParameters& parameters, SampleContent content,
                           SimulationResult result) {
  Simulation simulation;
  simulation.bicycle = bicycle;
  simulation.parameters = parameters;
  simulation.samples = result.trajectory.size();
  simulation.content = content;
  for (const output::TrajectoryColumn& column : output::trajectory_columns(content)) {
    py::array_t<double> values(static_cast<py::ssize_t>(result.trajectory.size()));
    double* out = values.mutable_data();
    for (const TrajectorySample& sample : result.trajectory) *out++ = column.of(sample);
    simulation.columns[py::str(column.name)] = values;
    simulation.units[py::str(column.name)] = column.unit;
  }
  simulation.summary = to_python(output::simulation_json(bicycle, result.summary));
  simulation.run = std::make_shared<const SimulationResult>(std::move(result));
  return simulation;
}

/// The run with samples of everything: what its samples omit computed from their states
/// (complete_sample), bit for bit what a run asking for everything computes. The summary is
/// the run's own (its drift and residuals measured on the samples it had).
/// @throws as complete_sample, for a sample whose accelerations or forces do not exist.
Simulation completed(const Simulation& s) {
  if (s.content == SampleContent::everything) return s;
  SimulationResult result = *s.run;
  const WhippleModel model(s.parameters);
  for (TrajectorySample& sample : result.trajectory) sample = complete_sample(model, sample);
  Simulation simulation = make_simulation(s.bicycle, s.parameters, SampleContent::everything, std::move(result));
  simulation.summary = s.summary;
  return simulation;
}

/// The samples' content named `name` (to_string(SampleContent)).
SampleContent sample_content_named(const std::string& name) {
  for (SampleContent content :
       {SampleContent::state, SampleContent::energy, SampleContent::accelerations, SampleContent::everything})
    if (name == to_string(content)) return content;
  throw py::value_error("sample_content: '" + name + "' is not one of state, energy, accelerations, everything");
}

/// The run's page for Jupyter: an iframe whose srcdoc is the whole page, so that its document,
/// styles and window.whippleViewer stay its own beside the notebook's and other runs' pages
/// (docs/python.md, "The animation page").
std::string page_iframe(const Simulation& s) {
  return concat({"<iframe style=\"width: 100%; height: 600px; border: 0\" srcdoc=\"",
                 html_text(animation::animation_page(s.bicycle, s.parameters, *completed(s).run)), "\"></iframe>"});
}

/// An entry of the summary for a table cell: a float in its shortest exact text.
std::string entry_text(py::handle value) {
  if (value.is_none()) return "none";
  if (py::isinstance<py::float_>(value)) return format_short(value.cast<double>());
  return py::str(value).cast<std::string>();
}

/// The run's summary (`simulate --json`) as two HTML tables: its entries (a dict's entries as
/// "name entry"), then the initial and final samples side by side with their units.
std::string summary_html(const Simulation& s) {
  std::vector<std::vector<std::string>> entries;
  for (const auto& [key, value] : s.summary) {
    const std::string name = py::str(key).cast<std::string>();
    if (name == "initial" || name == "final") continue;
    if (!py::isinstance<py::dict>(value)) {
      entries.push_back({name, entry_text(value)});
      continue;
    }
    for (const auto& [part, x] : value.cast<py::dict>())
      entries.push_back({concat({name, " ", py::str(part).cast<std::string>()}), entry_text(x)});
  }
  std::vector<std::vector<std::string>> samples;
  const py::dict initial = s.summary["initial"];
  const py::dict final = s.summary["final"];
  for (const auto& [key, x] : initial)
    samples.push_back({py::str(key).cast<std::string>(), entry_text(x), entry_text(final[key]),
                       s.units.contains(key) ? py::str(s.units[key]).cast<std::string>() : ""});
  return concat({html_table(concat({"Simulation of ", s.bicycle, ": summary"}), {"entry", "value"}, entries),
                 html_table("initial and final samples", {"quantity", "initial", "final", "unit"}, samples)});
}

/// How Jupyter shows a run: its summary above its animation page (page_iframe).
std::string simulation_html(const Simulation& s) {
  return concat({"<div class=\"whipple-simulation\">", summary_html(s), page_iframe(s), "</div>"});
}

InputFunction constant_input(double value) {
  return [value](double, const Vector8<double>&, const Vector8<double>&) { return value; };
}

Simulation simulate_bicycle(const ParameterSet& bicycle, double speed, double lean, double steer, double lean_rate,
                            double steer_rate, double yaw, double duration, double output_step, double fall_limit,
                            const std::string& integrator, double rtol, double atol, long max_steps,
                            std::optional<double> lean_torque, std::optional<double> steer_torque,
                            const py::object& inputs, const std::string& sample_content) {
  SimulationOptions options;
  options.sample_content = sample_content_named(sample_content);
  options.bicycle = bicycle.values;
  options.initial = {
      .psi = yaw, .phi = lean, .delta = steer, .phi_dot = lean_rate, .delta_dot = steer_rate, .v = speed};
  options.duration = duration;
  options.output_step = output_step;
  options.fall_limit = fall_limit;
  if (integrator != "ida" && integrator != "erk")
    throw py::value_error("integrator: '" + integrator + "' is not one of ida, erk");
  options.integrator = integrator == "erk" ? Integrator::erk : Integrator::ida;
  options.rtol = rtol;
  options.atol = atol;
  options.max_steps = max_steps;

  const auto error = std::make_shared<PythonError>();
  // By InputColumn: the argument giving each torque as a constant (T_thetaR: by inputs only).
  const std::pair<const char*, std::optional<double>> constants[kInputColumnCount] = {
      {"lean_torque", lean_torque}, {"steer_torque", steer_torque}, {nullptr, std::nullopt}};
  std::array<InputFunction*, kInputColumnCount> torques = {&options.T_phi, &options.T_delta, &options.T_thetaR};
  for (int c = 0; c < kInputColumnCount; ++c)
    if (const std::optional<double>& constant = constants[c].second) {
      if (!std::isfinite(*constant))
        throw py::value_error(concat({constants[c].first, ": ", format_exact(*constant), " is not a finite number"}));
      *torques[c] = constant_input(*constant);
    }
  if (!inputs.is_none()) {
    if (PyCallable_Check(inputs.ptr())) {
      for (const auto& [name, constant] : constants)
        if (constant)
          throw py::value_error(concat({name, " and a function as inputs: the function gives all three torques"}));
      const auto function = std::make_shared<PythonInputs>();
      function->function = inputs;
      function->error = error;
      for (int c = 0; c < kInputColumnCount; ++c)
        *torques[c] = [function, c](double t, const Vector8<double>& q, const Vector8<double>& u) {
          return function->at(c, t, q, u);
        };
    } else {
      const InputTable table = table_of(inputs);
      for (int c = 0; c < kInputColumnCount; ++c) {
        const auto column = static_cast<InputColumn>(c);
        if (!table.has(column)) continue;
        if (constants[c].second)
          throw py::value_error(
              concat({constants[c].first, " and inputs both give ", kInputColumnNames[c], ": give each torque once"}));
        *torques[c] = interpolated_input(table, column);
      }
    }
  }
  options.interrupt = InterruptPoll{error};

  SimulationResult result;
  try {
    py::gil_scoped_release release;
    result = simulate(options);
  } catch (const NoConfigurationError& e) {
    throw NoConfigurationError(concat({"initial state: ", e.what()}));
  } catch (const NonlinearModelError& e) {
    throw NonlinearModelError(concat({bicycle.name, ": ", e.what()}));
  } catch (...) {
    error->raise();  // a Python exception that ended the run comes first
    throw;
  }
  error->raise();
  return make_simulation(bicycle.name, bicycle.values, options.sample_content, std::move(result));
}

}  // namespace

void bind_simulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation", R"doc(
The result of whipple.simulate. Its columns are those of `whipple simulate --csv`, one numpy
array each, one value per output sample: t, the coordinates x_P, y_P, psi, phi, theta_B, delta,
theta_R, theta_F and their rates x_P_dot ... theta_F_dot, v, phi_ddot, delta_ddot, the contact
forces rear_longitudinal ... front_normal, kinetic_energy, potential_energy, total_energy,
holonomic_residual, nonholonomic_residual, vertical_velocity_residual, T_phi, T_delta,
T_thetaR. Read one as result["phi"] or result.phi; result.units["phi"] is its unit.
result.summary is the dict of `whipple simulate --json` (status, message, steps, the initial
and final samples, energy drift, residuals). A run asked for less than everything
(simulate(sample_content=...)) holds the columns of what it computed; result.complete() gives the
rest.)doc")
      .def_readonly("columns", &Simulation::columns, "every column by name, in the CSV's order (numpy arrays)")
      .def_readonly("units", &Simulation::units, "the unit of each column")
      .def_readonly("summary", &Simulation::summary, "the summary, as `whipple simulate --json`")
      .def_property_readonly(
          "status", [](const Simulation& s) { return s.summary["status"]; },
          "'completed', 'fell' (fall limit or a wheel's lift-off) or 'failed' (the integrator stopped)")
      .def_property_readonly(
          "message", [](const Simulation& s) { return s.summary["message"]; }, "what ended the run")
      .def("__getitem__",
           [](const Simulation& s, const std::string& name) -> py::object {
             if (!s.columns.contains(name)) throw py::key_error(name);
             return s.columns[py::str(name)];
           })
      .def("__getattr__",
           [](const Simulation& s, const std::string& name) -> py::object {
             if (!s.columns.contains(name)) throw py::attribute_error("Simulation has no column '" + name + "'");
             return s.columns[py::str(name)];
           })
      .def("__contains__", [](const Simulation& s, const std::string& name) { return s.columns.contains(name); })
      .def("__len__", [](const Simulation& s) { return s.samples; })
      .def_property_readonly(
          "sample_content", [](const Simulation& s) { return to_string(s.content); },
          "what the samples hold: 'state', 'energy', 'accelerations' or 'everything' (simulate's sample_content)")
      .def("complete", &completed,
           "the run with samples of everything: the columns its samples omit computed from their states, bit for "
           "bit what simulate(sample_content='everything') gives; the summary unchanged. Raises NonlinearModelError or "
           "NoConfigurationError for a sample whose accelerations or forces do not exist")
      .def(
          "to_html",
          [](const Simulation& s, const std::filesystem::path& path) {
            animation::write_animation_page(path, s.bicycle, s.parameters, *completed(s).run);
          },
          py::arg("path"),
          "writes the run's animation page to path: the page of `whipple simulate --animation` for the same "
          "input, byte for byte (docs/animation.md)")
      .def("_repr_html_", &simulation_html,
           "the summary's tables and the animation page in an iframe (srcdoc): how Jupyter shows a Simulation "
           "(docs/python.md)")
      .def("__repr__", [](const Simulation& s) {
        return concat({"<whipple.Simulation ", py::repr(py::str(s.bicycle)).cast<std::string>(), " ",
                       py::str(s.summary["status"]).cast<std::string>(), " at t = ", entry_text(s.summary["t_end"]),
                       " s, ", std::to_string(s.samples), " samples>"});
      });

  const SimulationOptions defaults;
  m.def("simulate", &simulate_bicycle, py::arg("bicycle") = benchmark_bicycle(), py::kw_only(),
        py::arg("speed") = defaults.initial.v, py::arg("lean") = 0.0, py::arg("steer") = 0.0,
        py::arg("lean_rate") = defaults.initial.phi_dot, py::arg("steer_rate") = 0.0, py::arg("yaw") = 0.0,
        py::arg("duration") = defaults.duration, py::arg("output_step") = defaults.output_step,
        py::arg("fall_limit") = defaults.fall_limit, py::arg("integrator") = "ida", py::arg("rtol") = defaults.rtol,
        py::arg("atol") = defaults.atol, py::arg("max_steps") = defaults.max_steps, py::arg("lean_torque") = py::none(),
        py::arg("steer_torque") = py::none(), py::arg("inputs") = py::none(), py::arg("sample_content") = "everything",
        R"doc(
A run of the nonlinear bicycle, as `whipple simulate` (defaults: the paper's section 8 run).

bicycle      the Bicycle (default: the benchmark)
speed        forward speed v = -rR theta_R_dot [m/s]
lean, steer  initial lean phi and steer delta [rad]
lean_rate, steer_rate  initial phi_dot, delta_dot [rad/s]
yaw          initial yaw psi [rad]
duration     length of the run [s]
output_step  time between output samples [s]
fall_limit   |phi| that ends the run as fallen [rad], in (0, pi/2)
integrator   'ida' (BDF on the DAE, the integrator of record) or 'erk' (explicit Runge-Kutta of
             order 8 on the ODE in independent coordinates, faster)
rtol, atol   relative and absolute tolerances (atol in m, rad, m/s, rad/s)
max_steps    integrator steps the run may take before it ends 'failed'
lean_torque, steer_torque  constant T_phi, T_delta [N m]
inputs       torques against time: a function inputs(t, q, u) -> (T_phi, T_delta, T_thetaR) [N m]
             (q, u: the eight coordinates and rates, in the order of the columns), called with
             the GIL; or a table, linear between rows and the last row held after, as a dict of
             columns {'t': [...], 'T_delta': [...], 'T_phi': [...], 'T_thetaR': [...]} (t and
             T_delta required) or a 2-D array with columns t, T_delta[, T_phi[, T_thetaR]], by
             the rules of `whipple simulate --inputs` (t strictly increasing, the first 0 or less).
             A torque comes from one source: a constant beside a table column of the same
             torque, or beside a function, raises ValueError.
sample_content  what each output sample computes, each what the one before holds and more:
             'state' (t, coordinates, rates, v, torques), 'energy' (and the energies and
             constraint residuals), 'accelerations' (and phi_ddot, delta_ddot), 'everything'
             (and the contact forces). The columns are those computed; less is faster, and
             Simulation.complete() gives the rest, bit for bit. With 'state' the summary's
             energy drift and residuals are NaN (not measured).

Returns a Simulation. A run that fell or failed is a result, not an error (see its status).
The GIL is released while it runs; Ctrl-C stops it at the next output sample with
KeyboardInterrupt, and an exception raised by an inputs function is raised again.
Raises ValueError for an option, bicycle or initial state the simulator refuses (the message
of the whipple command), TypeError for arguments of the wrong type.)doc");
}

}  // namespace whipple::python
