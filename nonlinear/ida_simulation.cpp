// The run by IDA: the index-1 DAE (dae_residual.hpp) in all sixteen unknowns.
#include <algorithm>
#include <vector>

#include "nonlinear/dae_jacobian.hpp"
#include "nonlinear/dae_residual.hpp"
#include "nonlinear/ida_integrator.hpp"
#include "nonlinear/simulation_run.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"

namespace whipple::detail {

namespace {

Vector8<double> part8(const double* y, int first) { return Eigen::Map<const Vector8<double>>(y + first); }

/// The DAE's algebraic unknowns: theta_B and the dependent rates. The local error test covers
/// the others, the independent state of the motion (docs/nonlinear-model.md, error test).
std::vector<bool> algebraic_components(const SpeedPartition& partition) {
  std::vector<bool> algebraic(dae::kSize, false);
  algebraic[dae::kQ + kThetaB] = true;
  for (int i : partition.dependent) algebraic[dae::kU + i] = true;
  return algebraic;
}

}  // namespace

void run_ida(const RunSetup& run, SimulationResult& result) {
  const SimulationOptions& options = run.options;
  const WhippleModel& model = run.model;
  SimulationSummary& summary = result.summary;
  // The rate split of the residual, re-picked at every output (speed_partition.hpp).
  SpeedPartition partition = run.start_partition;
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    const Eigen::Map<const dae::Vector<double>> y_map(y), yp_map(yp);
    Eigen::Map<dae::Vector<double>> r_map(r);
    r_map = dae_residual<double>(model, y_map, yp_map, run.inputs(t, part8(y, dae::kQ), part8(y, dae::kU)),
                                 partition);
  };

  // y' at t = 0: q' = u and u' by Kane's equations for the split, consistent with the residual
  // (docs/nonlinear-model.md, "Initial conditions").
  std::vector<double> y0(dae::kSize), yp0(dae::kSize);
  std::copy(run.start.q.begin(), run.start.q.end(), y0.begin() + dae::kQ);
  std::copy(run.start.u.begin(), run.start.u.end(), y0.begin() + dae::kU);
  std::copy(run.start.u.begin(), run.start.u.end(), yp0.begin() + dae::kQ);
  // Asked again: a run repeated by IDA after the explicit integrator failed must not let an
  // input's exception escape now.
  const std::optional<GeneralizedInputs<double>> tau0 = inputs_at_start(run, summary);
  if (!tau0) return;
  const Vector8<double> u_dot0 = state_forces(model, run.start.q, run.start.u, *tau0, partition).u_dot;
  std::copy(u_dot0.begin(), u_dot0.end(), yp0.begin() + dae::kU);

  IdaSettings settings;
  settings.rtol = options.rtol;
  settings.atol.assign(dae::kSize, options.atol);
  IdaIntegrator ida(residual, 0.0, y0, yp0, settings);
  ida.set_jacobian([&](double t, double cj, const double* y, const double* yp, double* J) {
    central_difference_jacobian(residual, dae::kSize, t, cj, y, yp, J);
  });
  ida.set_algebraic(algebraic_components(partition));
  ida.set_stop_time(options.duration);
  ida.set_roots(kRootCount, [&](double t, const double* y, const double*, double* g) {
    const Vector8<double> q = part8(y, dae::kQ), u = part8(y, dae::kU);
    event_functions(options, q[kPhi], state_forces(model, q, u, run.inputs(t, q, u), partition).contact, g);
  });

  // Appends the output at t: the interpolant's differential unknowns, with theta_B and the
  // dependent rates solved from them. The interpolant is error-controlled in the differential
  // unknowns only (docs/nonlinear-model.md, "How constraint drift is prevented"): those of the
  // split IDA took its last step in, which a re-pick at an earlier output inside the same step
  // has not changed yet.
  StateOnConstraints sample;
  SpeedPartition step_partition = partition;
  long repicked_after_step = -1;
  auto add_sample = [&](double t, const double* y) {
    if (ida.steps() > repicked_after_step) step_partition = partition;
    Eigen::Vector3d u_I;
    for (int j = 0; j < 3; ++j) u_I[j] = y[dae::kU + step_partition.independent[j]];
    try {
      state_from_independent(model, part8(y, dae::kQ), u_I, step_partition, sample);
    } catch (const std::exception& error) {  // a state the model cannot hold between two steps
      record_failure(t, error, summary);
      return;
    }
    append_sample(run, t, sample, result);
    // IDA's constraint residuals at its last step, where they are those of its Newton
    // iteration. The rate split of the steps to come is re-picked from the same state's G.
    const double* y_step = ida.step_y();
    const TreeState<double> step_tree = tree_geometry(model, part8(y_step, dae::kQ));
    const ConstraintJacobian<double> G_step = constraint_jacobian(step_tree);
    record_integrator_residuals(step_tree, G_step, part8(y_step, dae::kU), summary);
    if (update_partition(G_step, partition)) {
      ida.set_algebraic(algebraic_components(partition));
      ++summary.split_changes;
      repicked_after_step = ida.steps();
    }
  };

  add_sample(0.0, ida.y());
  for (long k = 1; k <= output_count(options) && summary.status == SimulationStatus::completed; ++k) {
    if (ida.steps() >= options.max_steps) {  // IDASetMaxNumSteps(0) would mean IDA's default
      record_step_budget_spent(options, summary);
      break;
    }
    ida.set_max_steps(options.max_steps - ida.steps());  // the run's budget, not each interval's
    const AdvanceOutcome outcome = ida.advance(output_time(options, k));
    if (outcome == AdvanceOutcome::failed) {
      // IDA checks its budget before each step, so a failure at the whole budget is that
      // (IDA_TOO_MUCH_WORK); any other fails an attempt within it.
      if (ida.steps() >= options.max_steps) {
        record_step_budget_spent(options, summary);
      } else {
        summary.status = SimulationStatus::failed;
        summary.message = ida.failure_message();
      }
      break;
    }
    add_sample(ida.t(), ida.y());
    if (outcome == AdvanceOutcome::root) {
      record_fall(ida.roots_found(), options.fall_limit, ida.t(), summary);
      break;
    }
  }
  summary.steps = ida.steps();
}

}  // namespace whipple::detail
