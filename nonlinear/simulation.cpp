#include "whipple/nonlinear/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "nonlinear/dae_jacobian.hpp"
#include "nonlinear/dae_residual.hpp"
#include "nonlinear/ida_integrator.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/constraint_projection.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {

const char* to_string(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::completed: return "completed";
    case SimulationStatus::fell: return "fell";
    case SimulationStatus::failed: return "failed";
  }
  return "unknown";
}

namespace {

Vector8<double> part8(const double* y, int first) { return Eigen::Map<const Vector8<double>>(y + first); }

double evaluate(const InputFunction& input, double t, const Vector8<double>& q,
                const Vector8<double>& u) {
  return input ? input(t, q, u) : 0.0;
}

/// Root functions: 0, 1: the fall limit on either side; 2, 3: rear and front normal force.
enum Root : int { kLeanRight, kLeanLeft, kRearNormal, kFrontNormal, kRootCount };

std::string fall_message(const std::vector<int>& found, double fall_limit, double t) {
  const std::string at = " at t = " + format_exact(t) + " s";
  if (found[kLeanRight] != 0 || found[kLeanLeft] != 0)
    return "|phi| passed the fall limit " + format_exact(fall_limit) + " rad" + at;
  if (found[kRearNormal] != 0) return "the rear wheel's normal force turned negative" + at;
  return "the front wheel's normal force turned negative" + at;
}

/// The accelerations and contact forces of a state by Kane's equations for the residual's
/// rate split (constrained_accelerations.hpp). @throws NoConfigurationError where singular.
struct StateForces {
  Vector8<double> u_dot;
  ContactForces<double> contact;
};
StateForces state_forces(const WhippleModel& model, const Vector8<double>& q,
                         const Vector8<double>& u, const GeneralizedInputs<double>& tau,
                         const SpeedPartition& partition) {
  const TreeState<double> state = tree_state(model, q, u);
  const auto solved = constrained_accelerations(model, state, dynamics_terms(model, state, tau), partition);
  if (!solved) throw NoConfigurationError("the contact constraints are degenerate (G rank deficient)");
  return {solved->u_dot, contact_forces(model, state, solved->u_dot, solved->lambda)};
}

/// A start with a normal force below zero cannot roll: the wheel would leave the ground at
/// once (for example the front wheel near crosswise, where the speed asks for an enormous yaw
/// rate). @throws InitialConditionError naming the wheel and the force.
void refuse_lift_off_at_start(const ContactForces<double>& contact) {
  const std::pair<double, const char*> wheels[] = {{contact.rear.normal, "rear"},
                                                   {contact.front.normal, "front"}};
  for (const auto& [normal, wheel] : wheels) {
    if (normal < 0.0)
      throw InitialConditionError(std::string("initial state: the ") + wheel +
                                  " wheel's normal force would be " + format_exact(normal) +
                                  " N: the wheel leaves the ground at once, so the start cannot roll");
  }
}

/// The DAE's algebraic unknowns: theta_B and the dependent rates. The local error test covers
/// the others, the independent state of the motion (docs/nonlinear-model.md, error test).
std::vector<bool> algebraic_components(const SpeedPartition& partition) {
  std::vector<bool> algebraic(dae::kSize, false);
  algebraic[dae::kQ + kThetaB] = true;
  for (int i : partition.dependent) algebraic[dae::kU + i] = true;
  return algebraic;
}

}  // namespace

SimulationResult simulate(const SimulationOptions& options) {
  options.validate();
  const std::clock_t cpu_start = std::clock();
  const WhippleModel model(options.bicycle);
  const ConsistentState start = consistent_state(model, options.initial);

  auto inputs = [&](double t, const Vector8<double>& q, const Vector8<double>& u) {
    GeneralizedInputs<double> tau;
    tau.T_phi = evaluate(options.T_phi, t, q, u);
    tau.T_delta = evaluate(options.T_delta, t, q, u);
    tau.T_thetaR = evaluate(options.T_thetaR, t, q, u);
    return tau;
  };
  // The rate split of the residual, re-picked at every output (speed_partition.hpp).
  SpeedPartition partition = best_partition(dynamics_terms(model, start.q, start.u, {}).G);
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    const Eigen::Map<const dae::Vector<double>> y_map(y), yp_map(yp);
    Eigen::Map<dae::Vector<double>> r_map(r);
    r_map = dae_residual<double>(model, y_map, yp_map, inputs(t, part8(y, dae::kQ), part8(y, dae::kU)),
                                 partition);
  };

  SimulationResult result;
  SimulationSummary& summary = result.summary;
  Trajectory& trajectory = result.trajectory;
  // y' at t = 0: q' = u and u' by Kane's equations for the split, consistent with the residual
  // (docs/nonlinear-model.md, "Initial conditions"). An input that throws here fails the run.
  std::vector<double> y0(dae::kSize), yp0(dae::kSize);
  std::copy(start.q.begin(), start.q.end(), y0.begin() + dae::kQ);
  std::copy(start.u.begin(), start.u.end(), y0.begin() + dae::kU);
  std::copy(start.u.begin(), start.u.end(), yp0.begin() + dae::kQ);
  GeneralizedInputs<double> tau0;
  try {
    tau0 = inputs(0.0, start.q, start.u);
  } catch (const std::exception& error) {
    summary.status = SimulationStatus::failed;
    summary.message = std::string("an input threw at t = 0 s: ") + error.what();
    summary.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    return result;
  }
  const StateForces forces0 = state_forces(model, start.q, start.u, tau0, partition);
  refuse_lift_off_at_start(forces0.contact);
  std::copy(forces0.u_dot.begin(), forces0.u_dot.end(), yp0.begin() + dae::kU);

  IdaSettings settings;
  settings.rtol = options.rtol;
  settings.atol.assign(dae::kSize, options.atol);
  IdaIntegrator ida(residual, 0.0, y0, yp0, settings);
  ida.set_jacobian([&](double t, double cj, const double* y, const double* yp, double* J) {
    central_difference_jacobian(residual, dae::kSize, t, cj, y, yp, J);
  });
  ida.set_algebraic(algebraic_components(partition));
  ida.set_stop_time(options.duration);
  // Events from the forces of IDA's state itself (constrained_accelerations.hpp), not from a noisy
  // multiplier: the lean limit on either side and each wheel's normal force.
  ida.set_roots(kRootCount, [&](double t, const double* y, const double*, double* g) {
    const Vector8<double> q = part8(y, dae::kQ), u = part8(y, dae::kU);
    const double phi = q[kPhi];
    g[kLeanRight] = options.fall_limit - phi;
    g[kLeanLeft] = options.fall_limit + phi;
    const ContactForces<double> forces = state_forces(model, q, u, inputs(t, q, u), partition).contact;
    g[kRearNormal] = forces.rear.normal;
    g[kFrontNormal] = forces.front.normal;
  });

  // Appends the output at t, projected onto the constraints (constraint_projection.hpp). An
  // input that throws here fails the run as it does inside IDA; the sample is then left out.
  auto add_sample = [&](double t, const double* y) {
    // IDA's constraint residuals at its last step, where they are those of its Newton
    // iteration (the interpolant at t is not error-controlled in the algebraic components).
    // The rate split is re-picked from the same state's G.
    const double* y_step = ida.step_y();
    const Vector8<double> q_step = part8(y_step, dae::kQ), u_step = part8(y_step, dae::kU);
    const DynamicsTerms<double> step = dynamics_terms(model, q_step, u_step, GeneralizedInputs<double>{});
    summary.max_integrator_holonomic_residual =
        std::max(summary.max_integrator_holonomic_residual, std::abs(step.Phi));
    summary.max_integrator_nonholonomic_residual =
        std::max(summary.max_integrator_nonholonomic_residual, (step.G * u_step).cwiseAbs().maxCoeff());
    if (update_partition(step.G, partition)) ida.set_algebraic(algebraic_components(partition));
    Vector8<double> q = part8(y, dae::kQ), u = part8(y, dae::kU);
    project_onto_constraints(model, q, u);
    try {
      trajectory.push_back(make_sample(model, t, q, u, inputs(t, q, u), partition));
    } catch (const std::exception& error) {
      if (summary.status == SimulationStatus::completed) {  // keep the first failure's message
        summary.status = SimulationStatus::failed;
        summary.message = "at t = " + format_exact(t) + " s: " + error.what();
      }
    }
  };

  add_sample(0.0, ida.y());
  // Output times k * output_step; the last is the duration itself.
  const auto intervals = static_cast<long>(std::ceil(options.duration / options.output_step * (1.0 - 1e-12)));
  for (long k = 1; k <= intervals && summary.status == SimulationStatus::completed; ++k) {
    const double t_out = std::min(static_cast<double>(k) * options.output_step, options.duration);
    ida.set_max_steps(options.max_steps - ida.steps());  // the run's budget, not each interval's
    const AdvanceOutcome outcome = ida.advance(t_out);
    if (outcome == AdvanceOutcome::failed) {
      summary.status = SimulationStatus::failed;
      summary.message = ida.failure_message();
      break;
    }
    add_sample(ida.t(), ida.y());
    if (outcome == AdvanceOutcome::root && summary.status == SimulationStatus::completed) {
      summary.status = SimulationStatus::fell;
      summary.message = fall_message(ida.roots_found(), options.fall_limit, ida.t());
      break;
    }
  }
  if (summary.status == SimulationStatus::completed)
    summary.message = "reached the duration " + format_exact(options.duration) + " s";

  summary.steps = ida.steps();
  summary.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  if (trajectory.empty()) return result;
  summary.t_end = trajectory.back().t;
  summary.initial = trajectory.front();
  summary.final = trajectory.back();
  summary.energy.initial = summary.initial.total;
  summary.energy.final = summary.final.total;
  for (const TrajectorySample& s : trajectory) {
    summary.energy.max_relative_drift =
        std::max(summary.energy.max_relative_drift,
                 std::abs(s.total - summary.energy.initial) / std::abs(summary.energy.initial));
    summary.max_holonomic_residual = std::max(summary.max_holonomic_residual, s.holonomic_residual);
    summary.max_nonholonomic_residual =
        std::max({summary.max_nonholonomic_residual, s.nonholonomic_residual, s.vertical_velocity_residual});
  }
  return result;
}

}  // namespace whipple
