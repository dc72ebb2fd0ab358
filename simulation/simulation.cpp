#include "whipple/simulation/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "simulation_run.hpp"
#include "whipple/common/cpu_time.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {

const char* to_string(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::completed:
      return "completed";
    case SimulationStatus::fell:
      return "fell";
    case SimulationStatus::failed:
      return "failed";
    case SimulationStatus::stopped:
      return "stopped";
  }
  return "unknown";
}

const char* to_string(FallEvent event) {
  switch (event) {
    case FallEvent::none:
      return "none";
    case FallEvent::lean_limit:
      return "lean_limit";
    case FallEvent::rear_lift_off:
      return "rear_lift_off";
    case FallEvent::front_lift_off:
      return "front_lift_off";
  }
  return "unknown";
}

namespace detail {

namespace {
double evaluate(const InputFunction& input, double t, const Vector8<double>& q, const Vector8<double>& u) {
  return input ? input(t, q, u) : 0.0;
}
}  // namespace

GeneralizedInputs<double> RunSetup::inputs(double t, const Vector8<double>& q, const Vector8<double>& u) const {
  GeneralizedInputs<double> tau;
  tau.T_phi = evaluate(options.T_phi, t, q, u);
  tau.T_delta = evaluate(options.T_delta, t, q, u);
  tau.T_thetaR = evaluate(options.T_thetaR, t, q, u);
  return tau;
}

void event_functions(const SimulationOptions& options, double phi, const ContactForces<double>& contact, double* g) {
  g[kLeanRight] = options.fall_limit - phi;
  g[kLeanLeft] = options.fall_limit + phi;
  g[kRearNormal] = contact.rear.normal;
  g[kFrontNormal] = contact.front.normal;
}

void record_fall(const std::vector<int>& found, double fall_limit, double t, SimulationSummary& summary) {
  if (summary.status != SimulationStatus::completed) return;  // a failure's message comes first
  const std::string at = " at t = " + format_exact(t) + " s";
  summary.status = SimulationStatus::fell;
  if (found[kLeanRight] != 0 || found[kLeanLeft] != 0) {
    summary.fall_event = FallEvent::lean_limit;
    summary.message = "|phi| passed the fall limit " + format_exact(fall_limit) + " rad" + at;
  } else if (found[kRearNormal] != 0) {
    summary.fall_event = FallEvent::rear_lift_off;
    summary.message = "the rear wheel's normal force turned negative" + at;
  } else {
    summary.fall_event = FallEvent::front_lift_off;
    summary.message = "the front wheel's normal force turned negative" + at;
  }
}

namespace {
/// The summary's energy drift and largest residuals with sample s (not for SampleContent::state,
/// which computes neither): E(0) is the first sample's energy.
void add_to_figures(const TrajectorySample& s, double E0, SimulationSummary& summary) {
  summary.energy.max_relative_drift =
      std::max(summary.energy.max_relative_drift, std::abs(s.total - E0) / std::abs(E0));
  summary.max_holonomic_residual = std::max(summary.max_holonomic_residual, s.holonomic_residual);
  summary.max_nonholonomic_residual =
      std::max({summary.max_nonholonomic_residual, s.nonholonomic_residual, s.vertical_velocity_residual});
}
}  // namespace

void append_sample(const RunSetup& run, double t, const StateOnConstraints& state, SimulationResult& result) {
  try {
    Trajectory& trajectory = result.trajectory;
    TrajectorySample sample =
        make_sample(run.model, t, state, run.inputs(t, state.q, state.u), run.options.sample_content);
    if (run.options.sample_content != SampleContent::state)
      add_to_figures(sample, trajectory.empty() ? sample.total : trajectory.front().total, result.summary);
    if (!run.options.keep_trajectory && trajectory.size() == 2)
      trajectory.back() = sample;  // the first and the latest only
    else
      trajectory.push_back(sample);
    if (run.options.interrupt && run.options.interrupt() && result.summary.status == SimulationStatus::completed) {
      result.summary.status = SimulationStatus::failed;
      result.summary.interrupted = true;
      result.summary.message = "interrupted at t = " + format_exact(t) + " s";
    } else if (run.options.stop_when && result.summary.status == SimulationStatus::completed &&
               run.options.stop_when(result.trajectory.back())) {
      result.summary.status = SimulationStatus::stopped;
      result.summary.message = "stopped at t = " + format_exact(t) + " s";
    }
  } catch (const std::exception& error) {
    record_failure(t, error, result.summary);
  }
}

void record_step_budget_spent(const SimulationOptions& options, SimulationSummary& summary) {
  summary.status = SimulationStatus::failed;
  summary.message = "took max_steps = " + std::to_string(options.max_steps) +
                    " steps before t = " + format_exact(options.duration) + " s";
}

void record_failure(double t, const std::exception& error, SimulationSummary& summary) {
  if (summary.status != SimulationStatus::completed) return;  // keep the first failure's message
  summary.status = SimulationStatus::failed;
  summary.message = "at t = " + format_exact(t) + " s: " + error.what();
}

void record_integrator_residuals(const TreeState<double>& tree, const ConstraintJacobian<double>& G,
                                 const Vector8<double>& u, SimulationSummary& summary) {
  summary.max_integrator_holonomic_residual =
      std::max(summary.max_integrator_holonomic_residual, std::abs(tree.p_CF[2]));
  summary.max_integrator_nonholonomic_residual =
      std::max(summary.max_integrator_nonholonomic_residual, (G * u).cwiseAbs().maxCoeff());
}

std::optional<GeneralizedInputs<double>> inputs_at_start(const RunSetup& run, SimulationSummary& summary) {
  try {
    return run.inputs(0.0, run.start.q, run.start.u);
  } catch (const std::exception& error) {
    summary.status = SimulationStatus::failed;
    summary.message = std::string("an input threw at t = 0 s: ") + error.what();
    return std::nullopt;
  }
}

long output_count(const SimulationOptions& options) {
  return static_cast<long>(std::ceil(options.duration / options.output_step * (1.0 - 1e-12)));
}

double output_time(const SimulationOptions& options, long k) {
  return std::min(static_cast<double>(k) * options.output_step, options.duration);
}

namespace {

/// A start with a normal force below zero cannot roll: the wheel would leave the ground at
/// once (for example the front wheel near crosswise, where the speed asks for an enormous yaw
/// rate). @throws InitialConditionError naming the wheel and the force.
void refuse_lift_off_at_start(const ContactForces<double>& contact) {
  const std::pair<double, const char*> wheels[] = {{contact.rear.normal, "rear"}, {contact.front.normal, "front"}};
  for (const auto& [normal, wheel] : wheels) {
    if (normal < 0.0)
      throw InitialConditionError(std::string("initial state: the ") + wheel + " wheel's normal force would be " +
                                  format_exact(normal) +
                                  " N: the wheel leaves the ground at once, so the start cannot roll");
  }
}

}  // namespace
}  // namespace detail

SimulationResult simulate(const SimulationOptions& options) {
  options.validate();
  const double cpu_start = thread_cpu_seconds();
  const WhippleModel model(options.bicycle);
  const ConsistentState start = consistent_state(model, options.initial);
  const ConstraintJacobian<double> start_G = constraint_jacobian(tree_geometry(model, start.q));
  const detail::RunSetup run{options, model, start, start_G, best_partition(start_G)};
  const Vector8<double>& q0 = run.start.q;
  const Vector8<double>& u0 = run.start.u;

  SimulationResult result;
  SimulationSummary& summary = result.summary;
  summary.integrator = options.integrator;
  // An input that throws at the start fails the run before any integration.
  const std::optional<GeneralizedInputs<double>> tau0 = detail::inputs_at_start(run, summary);
  if (!tau0) {
    summary.cpu_seconds = thread_cpu_seconds() - cpu_start;
    return result;
  }
  detail::refuse_lift_off_at_start(state_forces(model, q0, u0, *tau0, run.start_partition).contact);

  // The samples' storage in one allocation, not one per doubling: memory freed between runs
  // is then reused by the next run as it is, where a trajectory grown by doubling left the
  // allocator returning it to the system and each run touching fresh pages, each a page fault
  // (docs/performance.md, "Page faults"). At most kReservedSamples (some 20 MB); a longer
  // trajectory grows from there.
  constexpr double kReservedSamples = 65536.0;
  result.trajectory.reserve(
      options.keep_trajectory
          ? static_cast<std::size_t>(std::min(options.duration / options.output_step + 2.0, kReservedSamples))
          : 2);
  detail::run_integrators(run, result);
  const Trajectory& trajectory = result.trajectory;
  if (!trajectory.empty()) {
    summary.t_end = trajectory.back().t;
    try {
      summary.initial = complete_sample(model, trajectory.front());
      summary.final = complete_sample(model, trajectory.back());
    } catch (const std::exception& error) {  // what the run would have failed at, had it computed it
      detail::record_failure(trajectory.back().t, error, summary);
    }
    summary.energy.initial = summary.initial.total;
    summary.energy.final = summary.final.total;
    if (options.sample_content == SampleContent::state) {
      summary.energy.max_relative_drift = NAN;  // not measured: the samples hold no energy
      summary.max_holonomic_residual = summary.max_nonholonomic_residual = NAN;
    }
  }
  if (summary.status == SimulationStatus::completed)
    summary.message = "reached the duration " + format_exact(options.duration) + " s";
  summary.cpu_seconds = thread_cpu_seconds() - cpu_start;  // the summary's samples included
  return result;
}

}  // namespace whipple
