#include "simulate_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iterator>
#include <memory>
#include <utility>

#include "animation_output.hpp"
#include "bicycle_loading.hpp"
#include "cli_options.hpp"
#include "simulate_inputs.hpp"
#include "text_format.hpp"
#include "usage_error.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/nonlinear_json.hpp"
#include "whipple/output/trajectory_columns.hpp"
#include "whipple/simulation/simulation.hpp"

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
  simulation.initial = {.psi = options.yaw,
                        .phi = options.lean,
                        .delta = options.steer,
                        .phi_dot = options.lean_rate,
                        .delta_dot = options.steer_rate,
                        .v = options.speed};
  simulation.duration = options.duration;
  simulation.output_step = options.output_step;
  simulation.fall_limit = options.fall_limit;
  if (options.rtol) simulation.rtol = *options.rtol;
  if (options.atol) simulation.atol = *options.atol;
  if (options.max_steps) simulation.max_steps = *options.max_steps;
  simulation.integrator = options.integrator == "erk" ? Integrator::erk : Integrator::ida;
  // The summary needs the samples' energies and residuals; the files print every sample and
  // everything in it.
  const bool files = !options.csv.empty() || !options.animation.empty() || !options.video.path.empty();
  simulation.sample_content = files ? SampleContent::everything : SampleContent::energy;
  simulation.keep_trajectory = files;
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
  if (!options.animation.empty()) write_command_animation(options.animation, bicycle, result);
  const bool failed = result.summary.status == SimulationStatus::failed;
  SimulateResult out{
      options.format == OutputFormat::json ? output::to_json_text(output::simulation_json(bicycle.name, result.summary))
                                           : summary_text(bicycle.name, inputs.summary, result.summary),
      failed ? kSimulationFailedStatus : 0, failed ? "simulate: the run failed: " + result.summary.message : ""};
  if (!options.video.path.empty()) {
    try {
      write_command_video(options.video, bicycle, result);
    } catch (const UsageError& error) {  // the run's summary still printed, its files still written
      out.status = 2;
      out.failure = error.what();
    }
  }
  return out;
}

void add_simulate_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<SimulateOptions>();
  SimulateOptions& simulate = *options;
  auto* command =
      app.add_subcommand("simulate", "a run of the nonlinear bicycle (defaults: the paper's section 8 run)");
  add_bicycle_option(command, simulate.bicycle, simulate.accept_measured_inertia);
  const std::pair<const char*, double*> numbers[] = {
      {"--speed", &simulate.speed},           {"--lean", &simulate.lean},
      {"--steer", &simulate.steer},           {"--lean-rate", &simulate.lean_rate},
      {"--steer-rate", &simulate.steer_rate}, {"--yaw", &simulate.yaw},
      {"--duration", &simulate.duration},     {"--output-step", &simulate.output_step},
      {"--fall-limit", &simulate.fall_limit}};
  const char* units[] = {
      "forward speed v [m/s]",     "initial lean phi [rad]",          "initial steer delta [rad]",
      "initial lean rate [rad/s]", "initial steer rate [rad/s]",      "initial yaw psi [rad]",
      "length of the run [s]",     "time between output samples [s]", "|phi| that ends the run as fallen [rad]"};
  for (std::size_t i = 0; i < std::size(numbers); ++i) {
    command->add_option(numbers[i].first, *numbers[i].second, units[i])->check(kFinite)->capture_default_str();
  }
  command
      ->add_option("--integrator", simulate.integrator,
                   "ida: IDA's BDF on the DAE, the integrator of record; erk: explicit Runge-Kutta "
                   "of order 8 (DOP853) on the ODE in independent coordinates, faster")
      ->check(CLI::IsMember({"ida", "erk"}))
      ->capture_default_str();
  command
      ->add_option_function<double>(
          "--rtol", [&simulate](double x) { simulate.rtol = x; }, "relative tolerance (default 1e-10)")
      ->check(kFinite);
  command
      ->add_option_function<double>(
          "--atol", [&simulate](double x) { simulate.atol = x; }, "absolute tolerance (default 1e-12)")
      ->check(kFinite);
  command->add_option_function<long>(
      "--max-steps", [&simulate](long n) { simulate.max_steps = n; },
      "integrator steps the run may take before it ends failed (default 1000000)");
  command
      ->add_option_function<double>(
          "--lean-torque", [&simulate](double x) { simulate.lean_torque = x; },
          "constant lean torque T_phi [N m] (default 0)")
      ->check(kFinite);
  command
      ->add_option_function<double>(
          "--steer-torque", [&simulate](double x) { simulate.steer_torque = x; },
          "constant steer torque T_delta [N m] (default 0)")
      ->check(kFinite);
  command->add_option("--inputs", simulate.inputs,
                      "torques against time from FILE (CSV: t, T_delta, optional T_phi, T_thetaR; linear "
                      "between rows, the last held after)");
  command->add_option("--csv", simulate.csv, "write every output sample to FILE (CSV, header with units)");
  auto* video = command->add_option("--video", simulate.video.path,
                                    "draw the run as a video, FILE.mp4 (needs ffmpeg) or FILE.gif, by matplotlib "
                                    "(docs/animation.md, \"Videos\")");
  command->add_option("--fps", simulate.video.fps, "the video's frames per second")
      ->check(CLI::Range(1, 120))
      ->capture_default_str()
      ->needs(video);
  command->add_option("--size", simulate.video.size, "the video's WIDTHxHEIGHT [pixels]")
      ->check([](const std::string& size) {
        video_size(size);
        return std::string();
      })
      ->capture_default_str()
      ->needs(video);
  command->add_option("--animation", simulate.animation,
                      "write the run as a 3D animation to FILE.html: one self-contained page (three.js "
                      "inlined) that a browser opens from disk");
  add_format_flags(command, simulate.format, false);
  command->footer(
      "Exit status: 0 when the run completed or fell (physical outcomes), 2 for refused "
      "input (the CSV still written when only the page cannot be), 3 when the integrator failed (the "
      "summary is printed, the CSV and the page written).");
  command->callback([options, &chosen] {
    chosen.run = [options] {
      SimulateResult result = simulate_command(*options);
      return CommandOutput(std::move(result.output), result.status, std::move(result.failure));
    };
  });
}

}  // namespace whipple::app
