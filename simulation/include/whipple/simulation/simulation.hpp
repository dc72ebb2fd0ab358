// A simulation run of the nonlinear Whipple bicycle from consistent initial conditions, by
// IDA on the index-1 DAE (simulation/dae_residual.hpp) or by an explicit Runge-Kutta
// method (DOP853) on the ODE in independent coordinates (simulation/ode_model.hpp), sampled at fixed
// output times, ended by the duration, a fall (root-located) or an integrator failure.
#pragma once

#include <string>

#include "whipple/simulation/simulation_options.hpp"
#include "whipple/simulation/trajectory.hpp"

namespace whipple {

enum class SimulationStatus {
  completed,  ///< reached the duration
  fell,       ///< |phi| passed the fall limit, or a wheel's normal force turned negative
  failed,     ///< the integrator stopped (message has its message)
  stopped,    ///< SimulationOptions::stop_when ended it at a sample before the duration
};

/// "completed", "fell", "failed", "stopped".
const char* to_string(SimulationStatus status);

/// The event that ended a run "fell".
enum class FallEvent {
  none,            ///< the run did not fall
  lean_limit,      ///< |phi| passed the fall limit
  rear_lift_off,   ///< the rear wheel's normal force turned negative
  front_lift_off,  ///< the front wheel's normal force turned negative
};

/// "none", "lean_limit", "rear_lift_off", "front_lift_off".
const char* to_string(FallEvent event);

/// Energy over the run (with zero inputs the model is conservative).
struct EnergySummary {
  double initial{};             ///< total energy at t = 0 [J]
  double final{};               ///< total energy at the last sample [J]
  double max_relative_drift{};  ///< max over the samples of |E - E(0)| / |E(0)|
};

struct SimulationSummary {
  SimulationStatus status = SimulationStatus::completed;  ///< how the run ended
  std::string message;                                    ///< what ended it (the integrator's message on failure)
  FallEvent fall_event = FallEvent::none;                 ///< which event, for a run that fell
  Integrator integrator = Integrator::ida;                ///< the integrator that ran
  double t_end{};                                         ///< time of the last sample [s]
  long steps{};                                           ///< the integrator's internal steps
  /// How often the rate split was re-picked (speed_partition.hpp): where the starting
  /// split would turn singular, the run goes on in another.
  long split_changes{};
  /// Empty, or what the user should know of how the run was made: an explicit run that
  /// failed is repeated by IDA, and this says why.
  std::string note;
  /// The run was stopped by SimulationOptions::interrupt (its status is then failed).
  bool interrupted = false;
  TrajectorySample initial;            ///< the consistent initial state
  TrajectorySample final;              ///< the last sample
  EnergySummary energy;                ///< energy conservation
  double max_holonomic_residual{};     ///< max |Phi| over the samples [m]
  double max_nonholonomic_residual{};  ///< max contact-velocity residual over the samples [m/s]
  /// The same two maxima for the integrator's own states at its steps (IDA: the last step
  /// before each output time), from which the IDA samples take only the differential
  /// unknowns (docs/nonlinear-model.md): what the integrator itself holds.
  double max_integrator_holonomic_residual{};     ///< [m]
  double max_integrator_nonholonomic_residual{};  ///< [m/s]
  double cpu_seconds{};                           ///< processor time of the run, in the thread that ran it [s]
};

struct SimulationResult {
  SimulationSummary summary;  ///< status and figures of merit
  Trajectory trajectory;      ///< samples at 0, output_step, 2 output_step, ..., t_end
};

/// Runs the simulation. Outputs at k * output_step and at the duration; a fall adds the
/// sample at the exact event time and ends the run. An exception from an input function
/// ends the run "failed" with its message (the trajectory then holds the samples before it,
/// none if it threw at t = 0, and the summary's initial and final samples are then zero).
/// @throws SimulationOptionsError, InitialConditionError (bad options),
///   NonlinearModelError (a bicycle the model cannot represent),
///   NoConfigurationError (an initial lean or steer with no configuration).
/// @throws InitialConditionError also for a start where a wheel's normal force is negative
///   (it would leave the ground at once).
SimulationResult simulate(const SimulationOptions& options);

}  // namespace whipple
