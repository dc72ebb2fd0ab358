#include "app/simulate_command.hpp"

#include <cstdio>
#include <utility>

#include "app/contact_forces_output.hpp"
#include "app/json_output.hpp"
#include "app/simulate_inputs.hpp"
#include "app/text_format.hpp"
#include "whipple/common/csv.hpp"
#include "app/usage_error.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/simulation.hpp"

namespace whipple::app {
namespace {

/// Units of the coordinates and of their rates, by Coordinate.
constexpr const char* kCoordinateUnits[kCoordinateCount] = {"m", "m", "rad", "rad", "rad", "rad", "rad", "rad"};
constexpr const char* kRateUnits[kCoordinateCount] = {"m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s", "rad/s"};

std::string rate_name(int i) {
  std::string name(kCoordinateNames[i]);
  name += "_dot";
  return name;
}

Json sample_json(const TrajectorySample& s) {
  Json json = {{"t", s.t}};
  for (int i = 0; i < kCoordinateCount; ++i) json[std::string(kCoordinateNames[i])] = s.q[i];
  for (int i = 0; i < kCoordinateCount; ++i) json[rate_name(i)] = s.u[i];
  json["v"] = s.v;
  json["phi_ddot"] = s.phi_ddot;
  json["delta_ddot"] = s.delta_ddot;
  json["inputs"] = {{"T_phi", s.inputs.T_phi}, {"T_delta", s.inputs.T_delta}, {"T_thetaR", s.inputs.T_thetaR}};
  json["contact_forces"] = contact_forces_json(s.contact);
  json["energy"] = {{"kinetic", s.kinetic}, {"potential", s.potential}, {"total", s.total}};
  json["residuals"] = {{"holonomic", s.holonomic_residual},
                       {"nonholonomic", s.nonholonomic_residual},
                       {"vertical_velocity", s.vertical_velocity_residual}};
  return json;
}

std::string summary_json(const std::string& bicycle, const SimulationSummary& s) {
  return to_json_text({{"bicycle", bicycle},
                       {"status", to_string(s.status)},
                       {"message", s.message},
                       {"integrator", to_string(s.integrator)},
                       {"t_end", s.t_end},
                       {"steps", s.steps},
                       {"split_changes", s.split_changes},
                       {"note", s.note},
                       {"initial", sample_json(s.initial)},
                       {"final", sample_json(s.final)},
                       {"energy", {{"initial", s.energy.initial},
                                   {"final", s.energy.final},
                                   {"max_relative_drift", s.energy.max_relative_drift}}},
                       {"max_holonomic_residual", s.max_holonomic_residual},
                       {"max_nonholonomic_residual", s.max_nonholonomic_residual},
                       {"max_integrator_holonomic_residual", s.max_integrator_holonomic_residual},
                       {"max_integrator_nonholonomic_residual", s.max_integrator_nonholonomic_residual},
                       {"cpu_seconds", s.cpu_seconds}});
}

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
    row(std::string(kCoordinateNames[i]), s.initial.q[i], s.final.q[i], kCoordinateUnits[i]);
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

/// One column of the CSV: its header and its value in a sample.
struct Column {
  std::string header;
  double (*value)(const TrajectorySample&, int);
  int index;
};

std::vector<Column> csv_columns() {
  std::vector<Column> columns = {{"t [s]", [](const TrajectorySample& s, int) { return s.t; }, 0}};
  for (int i = 0; i < kCoordinateCount; ++i) {
    std::string header(kCoordinateNames[i]);
    header += " [";
    header += kCoordinateUnits[i];
    header += ']';
    columns.push_back({header, [](const TrajectorySample& s, int k) { return s.q[k]; }, i});
  }
  for (int i = 0; i < kCoordinateCount; ++i) {
    std::string header = rate_name(i);
    header += " [";
    header += kRateUnits[i];
    header += ']';
    columns.push_back({header, [](const TrajectorySample& s, int k) { return s.u[k]; }, i});
  }
  using S = const TrajectorySample&;
  const std::pair<const char*, double (*)(S, int)> scalars[] = {
      {"v [m/s]", [](S s, int) { return s.v; }},
      {"phi_ddot [rad/s^2]", [](S s, int) { return s.phi_ddot; }},
      {"delta_ddot [rad/s^2]", [](S s, int) { return s.delta_ddot; }},
      {"rear_longitudinal [N]", [](S s, int) { return s.contact.rear.longitudinal; }},
      {"rear_lateral [N]", [](S s, int) { return s.contact.rear.lateral; }},
      {"rear_normal [N]", [](S s, int) { return s.contact.rear.normal; }},
      {"front_longitudinal [N]", [](S s, int) { return s.contact.front.longitudinal; }},
      {"front_lateral [N]", [](S s, int) { return s.contact.front.lateral; }},
      {"front_normal [N]", [](S s, int) { return s.contact.front.normal; }},
      {"kinetic_energy [J]", [](S s, int) { return s.kinetic; }},
      {"potential_energy [J]", [](S s, int) { return s.potential; }},
      {"total_energy [J]", [](S s, int) { return s.total; }},
      {"holonomic_residual [m]", [](S s, int) { return s.holonomic_residual; }},
      {"nonholonomic_residual [m/s]", [](S s, int) { return s.nonholonomic_residual; }},
      {"vertical_velocity_residual [m/s]", [](S s, int) { return s.vertical_velocity_residual; }},
      // The torques applied: last, so that a reader of the columns before them by position
      // reads the same columns with or without inputs.
      {"T_phi [N m]", [](S s, int) { return s.inputs.T_phi; }},
      {"T_delta [N m]", [](S s, int) { return s.inputs.T_delta; }},
      {"T_thetaR [N m]", [](S s, int) { return s.inputs.T_thetaR; }}};
  for (const auto& [header, value] : scalars) columns.push_back({header, value, 0});
  return columns;
}

std::string trajectory_csv(const Trajectory& trajectory) {
  const std::vector<Column> columns = csv_columns();
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) out += ',';
    out += columns[c].header;
  }
  out += '\n';
  for (const TrajectorySample& s : trajectory) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) out += ',';
      out += csv_number(columns[c].value(s, columns[c].index));
    }
    out += '\n';
  }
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
  const ParameterSet bicycle = load_bicycle(options.bicycle);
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
  if (!options.csv.empty()) write_file_atomically(options.csv, trajectory_csv(result.trajectory));
  return {options.format == OutputFormat::json ? summary_json(bicycle.name, result.summary)
                                               : summary_text(bicycle.name, inputs.summary, result.summary),
          result.summary.status == SimulationStatus::failed ? kSimulationFailedStatus : 0};
}

}  // namespace whipple::app
