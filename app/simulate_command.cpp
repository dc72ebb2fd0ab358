#include "simulate_command.hpp"

#include <cstdio>
#include <utility>

#include "bicycle_loading.hpp"
#include "simulate_inputs.hpp"
#include "text_format.hpp"
#include "usage_error.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/simulation/simulation.hpp"
#include "whipple/output/nonlinear_json.hpp"
#include "whipple/output/trajectory_columns.hpp"

namespace whipple::app {
namespace {

/// `inputs`: the line naming the applied torques, empty without them.
std::string summary_text(const std::string& bicycle, const std::string& inputs, const SimulationSummary& s) {
  std::string out = "bicycle: ";
  out += bicycle;
  out += "\nstatus: ";
  out += to_string(s.status);
  out += " (";
  out += s.message;
  out += ")\n";
  if (!s.note.empty()) out += "note: " + s.note + "\n";
  out += inputs;
  char line[200];
  std::snprintf(line, sizeof line, "%-9s %24s %24s\n", "", "initial", "final");
  out += line;
  const auto row = [&](const std::string& name, double a, double b, const char* unit) {
    std::snprintf(line, sizeof line, "%-9s %24s %24s  %s\n", name.c_str(), text_number(a).c_str(),
                  text_number(b).c_str(), unit);
    out += line;
  };
  row("t", s.initial.t, s.final.t, "s");
  for (int i = 0; i < kCoordinateCount; ++i) {
    const output::TrajectoryColumn& column = output::trajectory_columns()[1 + i];  // after t
    row(column.name, s.initial.q[i], s.final.q[i], column.unit.c_str());
  }
  row("phi_dot", s.initial.u[kPhi], s.final.u[kPhi], "rad/s");
  row("delta_dot", s.initial.u[kDelta], s.final.u[kDelta], "rad/s");
  row("v", s.initial.v, s.final.v, "m/s");
  row("energy", s.energy.initial, s.energy.final, "J");
  std::snprintf(line, sizeof line,
                "max relative energy drift %s, max |Phi| %s m, max contact velocity %s m/s\n"
                "%ld %s steps, %s s of CPU\n",
                text_number(s.energy.max_relative_drift).c_str(), text_number(s.max_holonomic_residual).c_str(),
                text_number(s.max_nonholonomic_residual).c_str(), s.steps, to_string(s.integrator),
                text_number(s.cpu_seconds).c_str());
  out += line;
  return out;
}

SimulationOptions simulation_options(const SimulateOptions& options, const BicycleParameters& bicycle,
                                     const SimulateInputs& inputs) {
  SimulationOptions simulation;
  simulation.bicycle = bicycle;
  simulation.initial = {.psi = options.yaw, .phi = options.lean, .delta = options.steer,
                        .phi_dot = options.lean_rate, .delta_dot = options.steer_rate, .v = options.speed};
  simulation.duration = options.duration;
  simulation.output_step = options.output_step;
  simulation.fall_limit = options.fall_limit;
  if (options.rtol) simulation.rtol = *options.rtol;
  if (options.atol) simulation.atol = *options.atol;
  if (options.max_steps) simulation.max_steps = *options.max_steps;
  simulation.integrator = options.integrator == "erk" ? Integrator::erk : Integrator::ida;
  simulation.T_phi = inputs.T_phi;
  simulation.T_delta = inputs.T_delta;
  simulation.T_thetaR = inputs.T_thetaR;
  return simulation;
}

}  // namespace

SimulateResult simulate_command(const SimulateOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const SimulateInputs inputs = simulate_inputs(options);
  const SimulationResult result = [&] {
    // The library's typed errors name the field and the rule (input errors: exit status 2);
    // two gain the context the library does not know: the initial state, the bicycle.
    try {
      return simulate(simulation_options(options, bicycle.values, inputs));
    } catch (const NoConfigurationError& error) {
      throw UsageError(std::string("initial state: ") + error.what());
    } catch (const NonlinearModelError& error) {
      throw UsageError(bicycle.name + ": " + error.what());
    }
  }();
  if (!options.csv.empty()) write_file_atomically(options.csv, output::trajectory_csv(result.trajectory));
  const bool failed = result.summary.status == SimulationStatus::failed;
  return {options.format == OutputFormat::json ? output::to_json_text(output::simulation_json(bicycle.name, result.summary))
                                               : summary_text(bicycle.name, inputs.summary, result.summary),
          failed ? kSimulationFailedStatus : 0, failed ? "simulate: the run failed: " + result.summary.message : ""};
}

}  // namespace whipple::app
