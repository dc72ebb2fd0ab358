// What a simulation run shares between its two integrators (simulation.cpp): the model and
// the consistent start, the inputs, the events and the samples. Each integrator's run
// (ida_simulation.cpp, erk_simulation.cpp) fills the trajectory, the status and its message,
// the step count and the integrator's own constraint residuals; simulate() the rest.
#pragma once

#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/speed_partition.hpp"
#include "whipple/simulation/initial_conditions.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::detail {

struct RunSetup {
  const SimulationOptions& options;
  const WhippleModel& model;
  ConsistentState start;
  ConstraintJacobian<double> start_G;  ///< G at the start
  SpeedPartition start_partition;      ///< best_partition of start_G (pitch rate free)

  /// The options' input functions at (t, q, u) (zero where empty).
  GeneralizedInputs<double> inputs(double t, const Vector8<double>& q, const Vector8<double>& u) const;
};

/// The inputs at the consistent start (t = 0), or nullopt when an input threw: the run has
/// then failed with the message saying so.
std::optional<GeneralizedInputs<double>> inputs_at_start(const RunSetup& run, SimulationSummary& summary);

/// Root functions: 0, 1: the fall limit on either side; 2, 3: rear and front normal force.
enum Root : int { kLeanRight, kLeanLeft, kRearNormal, kFrontNormal, kRootCount };

/// The kRootCount event functions at a state with lean phi and the contact forces of its
/// own accelerations (state_forces in trajectory.hpp), not of a noisy multiplier.
void event_functions(const SimulationOptions& options, double phi, const ContactForces<double>& contact, double* g);

/// Ends a run that stopped at a root "fell" (unless it failed already): the event among the
/// roots found and the message naming it and the time t.
void record_fall(const std::vector<int>& found, double fall_limit, double t, SimulationSummary& summary);

/// Appends the sample of a state on the constraints at t. An input or a solve that throws
/// fails the run (the first failure's message is kept) and the sample is left out. Then asks
/// the options' interrupt whether to stop, and if so ends the run interrupted.
void append_sample(const RunSetup& run, double t, const StateOnConstraints& state, SimulationResult& result);

/// Ends the run failed for having taken options.max_steps steps before the duration, in the
/// same words for both integrators.
void record_step_budget_spent(const SimulationOptions& options, SimulationSummary& summary);

/// Ends the run failed at t with the error's message, unless it has failed already (the first
/// failure's message is kept).
void record_failure(double t, const std::exception& error, SimulationSummary& summary);

/// Raises the summary's integrator residuals to those of the integrator's own state: its tree
/// configuration, G there and the rates u.
void record_integrator_residuals(const TreeState<double>& tree, const ConstraintJacobian<double>& G,
                                 const Vector8<double>& u, SimulationSummary& summary);

/// The output times: k * output_step for k = 1 .. output_count(), the last the duration.
long output_count(const SimulationOptions& options);
double output_time(const SimulationOptions& options, long k);

/// The run by the options' integrator, which sets summary.integrator to the one that ran:
/// both_integrators.cpp (IDA, or DOP853 with IDA where DOP853 fails) or, in the WebAssembly
/// build, explicit_integrator_only.cpp (DOP853 alone).
void run_integrators(const RunSetup& run, SimulationResult& result);

/// The run by IDA on the index-1 DAE.
void run_ida(const RunSetup& run, SimulationResult& result);
/// The run by the explicit Runge-Kutta method (DOP853) on the ODE in independent coordinates.
void run_erk(const RunSetup& run, SimulationResult& result);

}  // namespace whipple::detail
