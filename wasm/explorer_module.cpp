// The functions of the explorer page's WebAssembly module (embind; docs/explore.md): the
// bicycle as the JSON document of core/parameters_json.hpp, every answer a JSON document of
// output/ as the `whipple` command prints it with --json. A run answers its summary and keeps
// itself, so that its animation page's data (animation/animation_data.hpp) are built only when
// the page shows it. Nothing throws into JavaScript: a
// refused input is {"status": "refused", "message": ...} with the message the command names.
#include <emscripten/bind.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "whipple/animation/animation_data.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/linear_json.hpp"
#include "whipple/output/simulation_json.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::explorer {
namespace {

/// The bicycle of the page, read and validated as `whipple --bicycle FILE.json` reads it;
/// `source` names it in messages where the command names the file.
ParameterSet read_bicycle(const std::string& bicycle_json, const std::string& source) {
  std::istringstream in(bicycle_json);
  return read_parameters_json(in, source, source);
}

std::string refused(const std::string& message) {
  return output::to_json_text({{"status", "refused"}, {"message", message}});
}

/// The constant torque `value` [N m] of `simulate --lean-torque` and `--steer-torque`.
InputFunction constant_torque(double value) {
  return [value](double, const Vector8<double>&, const Vector8<double>&) { return value; };
}

/// The start {speed, lean, steer, lean_rate, steer_rate, duration, lean_torque, steer_torque}
/// (each optional, the defaults of `whipple simulate`) as the options of `whipple simulate
/// --integrator erk`.
SimulationOptions run_options(const ParameterSet& bicycle, const nlohmann::json& start) {
  SimulationOptions options;
  options.bicycle = bicycle.values;
  options.integrator = Integrator::erk;
  options.initial.v = start.value("speed", options.initial.v);
  options.initial.phi = start.value("lean", options.initial.phi);
  options.initial.delta = start.value("steer", options.initial.delta);
  options.initial.phi_dot = start.value("lean_rate", options.initial.phi_dot);
  options.initial.delta_dot = start.value("steer_rate", options.initial.delta_dot);
  options.duration = start.value("duration", options.duration);
  options.T_phi = constant_torque(start.value("lean_torque", 0.0));
  options.T_delta = constant_torque(start.value("steer_torque", 0.0));
  return options;
}

/// The last run that ran (a refused one is not kept), for the page's scene.
struct KeptRun {
  ParameterSet bicycle;
  SimulationResult run;
};
std::optional<KeptRun>& kept_run() {
  static std::optional<KeptRun> kept;
  return kept;
}

}  // namespace

/// The built-in bicycle `name` ("benchmark", "simplified") as the page's JSON document.
std::string builtin_bicycle_json(const std::string& name) {
  try {
    std::ostringstream out;
    write_parameters_json(out, load_bicycle(name));
    return out.str();
  } catch (const std::exception& error) {
    return refused(error.what());
  }
}

/// The message of a refused bicycle, or "" for one the model takes.
std::string bicycle_refusal(const std::string& bicycle_json, const std::string& source) {
  try {
    read_bicycle(bicycle_json, source);
    return "";
  } catch (const Error& error) {
    return error.what();
  }
}

/// The run from `start_json`: `whipple simulate --integrator erk --json`'s summary. The run is
/// kept for last_run_animation_json().
std::string run_json(const std::string& bicycle_json, const std::string& source, const std::string& start_json) {
  try {
    const ParameterSet bicycle = read_bicycle(bicycle_json, source);
    const SimulationOptions options = run_options(bicycle, nlohmann::json::parse(start_json));
    try {
      SimulationResult run = simulate(options);
      std::string summary = output::to_json_text(output::simulation_json(bicycle.name, run.summary));
      kept_run() = KeptRun{bicycle, std::move(run)};
      return summary;
    } catch (const NoConfigurationError& error) {  // the context `whipple simulate` adds
      return refused(std::string("initial state: ") + error.what());
    } catch (const NonlinearModelError& error) {
      return refused(bicycle.name + ": " + error.what());
    }
  } catch (const std::exception& error) {
    return refused(error.what());
  }
}

/// The data of the last run's `--animation` page; "" before any run and for a run without a
/// sample (an input threw at t = 0), which has nothing to show.
std::string last_run_animation_json() {
  const std::optional<KeptRun>& kept = kept_run();
  if (!kept) return "";
  try {
    return animation::animation_data(kept->bicycle.name, kept->bicycle.values, kept->run);
  } catch (const std::exception&) {
    return "";
  }
}

/// `whipple speeds --json`.
std::string critical_speeds_json(const std::string& bicycle_json, const std::string& source) {
  try {
    const ParameterSet bicycle = read_bicycle(bicycle_json, source);
    return output::to_json_text(
        output::speeds_json(bicycle.name, critical_speeds(linear_model(bicycle.values), bicycle.values.g)));
  } catch (const std::exception& error) {
    return refused(error.what());
  }
}

/// `whipple eigen --speeds v1,v2,... --json` for the speeds of `speeds_json`, a JSON array.
std::string eigenvalues_json(const std::string& bicycle_json, const std::string& source,
                             const std::string& speeds_json) {
  try {
    const ParameterSet bicycle = read_bicycle(bicycle_json, source);
    const std::vector<double> speeds = nlohmann::json::parse(speeds_json).get<std::vector<double>>();
    return output::to_json_text(
        output::eigen_json(bicycle.name, eigen_sweep(linear_model(bicycle.values), speeds, bicycle.values.g)));
  } catch (const std::exception& error) {
    return refused(error.what());
  }
}

}  // namespace whipple::explorer

EMSCRIPTEN_BINDINGS(whipple_explorer) {
  emscripten::function("builtinBicycleJson", &whipple::explorer::builtin_bicycle_json);
  emscripten::function("bicycleRefusal", &whipple::explorer::bicycle_refusal);
  emscripten::function("runJson", &whipple::explorer::run_json);
  emscripten::function("lastRunAnimationJson", &whipple::explorer::last_run_animation_json);
  emscripten::function("criticalSpeedsJson", &whipple::explorer::critical_speeds_json);
  emscripten::function("eigenvaluesJson", &whipple::explorer::eigenvalues_json);
}
