// Options of one simulation run, Ceres-style: a plain struct whose {} defaults are the
// paper's section 8 run, and validate() that rejects what the integrator cannot use.
#pragma once

#include <functional>

#include "whipple/common/error.hpp"

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameters.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/simulation/initial_conditions.hpp"
#include "whipple/simulation/trajectory.hpp"

namespace whipple {

/// An applied input as a function of (t, q, u); an empty function means zero.
using InputFunction = std::function<double(double t, const Vector8<double>& q, const Vector8<double>& u)>;

/// An option that breaks a rule; the message names the field and the rule.
class SimulationOptionsError : public InputError {
 public:
  using InputError::InputError;
};

/// The integrator of a run. Both integrate the same equations: IDA, the integrator of
/// record, the index-1 DAE in all sixteen unknowns by variable-order BDF; ERK, the ODE in
/// the independent coordinates and speeds by Dormand and Prince's explicit Runge-Kutta method
/// of order 8 (DOP853)
/// (docs/nonlinear-model.md, "Two integrators"), several times faster on this non-stiff model.
enum class Integrator { ida, erk };

/// "ida", "erk".
const char* to_string(Integrator integrator);

struct SimulationOptions {
  /// The bicycle (default: the benchmark bicycle of Table 1).
  BicycleParameters bicycle = benchmark_bicycle().values;
  /// Initial state (default: section 8, upright, v = 4.6 m/s, phi_dot = 0.5 rad/s).
  InitialConditions initial{.phi_dot = 0.5, .v = 4.6};
  double duration = 5.0;                    ///< length of the run [s] (section 8: 5 s)
  double output_step = 0.01;                ///< time between trajectory samples [s]
  double fall_limit = 1.2;                  ///< the run ends "fell" when |phi| exceeds this [rad]
  Integrator integrator = Integrator::ida;  ///< the integrator of the run
  /// The relative tolerance: governs the coordinates and rates of order 1 and larger.
  double rtol = 1e-10;
  /// The absolute tolerance for coordinates [m, rad] and rates [m/s, rad/s]: governs
  /// those near 0 (lean, steer and their rates in a dying oscillation). These defaults keep
  /// the section 8 run's energy within 1e-9 relative (test_simulation_section8);
  /// docs/nonlinear-model.md says which unknowns they weigh.
  double atol = 1e-12;
  /// The most integrator steps the whole run may take; past it the run ends "failed" (a bound on
  /// the cost of any one run in a study), far above what the random starts over the admissible
  /// range take (test_simulation_robustness counts their steps).
  long max_steps = 1000000;
  /// What each sample of the trajectory holds (trajectory.hpp): a caller that reads less asks
  /// for less, and the run is faster. The summary's initial and final samples hold everything
  /// (complete_sample); its energy drift and largest residuals are the samples' and are NaN
  /// for SampleContent::state, which does not compute them.
  SampleContent sample_content = SampleContent::everything;
  /// Whether the trajectory keeps every sample; false: its first and last only, for a caller
  /// that reads the summary alone (its figures are those of every sample either way, taken as
  /// the samples are made). A run then writes no memory per sample: in a new process each page
  /// a trajectory first touches is a page fault (docs/performance.md, "Page faults").
  bool keep_trajectory = true;
  InputFunction T_phi;     ///< lean torque [N m] (generalized force on phi), zero if empty
  InputFunction T_delta;   ///< steer torque between H and B [N m], zero if empty
  InputFunction T_thetaR;  ///< rear drive torque between R and B [N m], zero if empty
  /// Asked after every output sample whether to stop: a run for which it returns true ends
  /// "failed" there, interrupted (SimulationSummary::interrupted), with the samples so far.
  /// Empty: never. For a caller that lets its user stop a long run (Ctrl-C in Python).
  std::function<bool()> interrupt;
  /// Asked after every output sample, t = 0 included, with that sample: a run for which it
  /// returns true ends "stopped" there. Empty: never. For a caller that decides the fate of
  /// a run as it goes (the studies' outcome rules) and needs no samples past the decision.
  std::function<bool(const TrajectorySample&)> stop_when;

  /// @throws InitialConditionError for a non-finite initial condition.
  /// @throws SimulationOptionsError naming the field: a non-finite number; duration <= 0;
  ///   output_step <= 0 or more than 1e7 samples; fall_limit outside (0, pi/2); rtol outside
  ///   [1e-14, 0.1]; atol <= 0; max_steps < 1; an initial |phi| not below fall_limit.
  void validate() const;
};

}  // namespace whipple
