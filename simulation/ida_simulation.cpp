// The run by IDA: the index-1 DAE (dae_residual.hpp) in all sixteen unknowns, taken step by
// step (IDA_ONE_STEP) with the outputs interpolated and the rate split re-picked between steps.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "dae_jacobian.hpp"
#include "dae_residual.hpp"
#include "simulation_run.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/integrators/ida_integrator.hpp"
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

/// y' of a state on the constraints: q' = u and u' by Kane's equations for the split,
/// consistent with the residual (docs/nonlinear-model.md, "Initial conditions").
std::vector<double> consistent_derivative(const WhippleModel& model, const Vector8<double>& q, const Vector8<double>& u,
                                          const GeneralizedInputs<double>& tau, const SpeedPartition& partition) {
  std::vector<double> yp(dae::kSize);
  std::copy(u.begin(), u.end(), yp.begin() + dae::kQ);
  const Vector8<double> u_dot = state_forces(model, q, u, tau, partition).u_dot;
  std::copy(u_dot.begin(), u_dot.end(), yp.begin() + dae::kU);
  return yp;
}

}  // namespace

void run_ida(const RunSetup& run, SimulationResult& result) {
  const SimulationOptions& options = run.options;
  const WhippleModel& model = run.model;
  SimulationSummary& summary = result.summary;
  // The rate split of the residual, re-picked after every step (speed_partition.hpp).
  SpeedPartition partition = run.start_partition;
  DaeResidual dae_residual(model);
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    const Eigen::Map<const dae::Vector<double>> y_map(y), yp_map(yp);
    Eigen::Map<dae::Vector<double>> r_map(r);
    r_map = dae_residual(y_map, yp_map, run.inputs(t, part8(y, dae::kQ), part8(y, dae::kU)), partition);
  };

  std::vector<double> y0(dae::kSize);
  std::copy(run.start.q.begin(), run.start.q.end(), y0.begin() + dae::kQ);
  std::copy(run.start.u.begin(), run.start.u.end(), y0.begin() + dae::kU);
  // Asked again: a run repeated by IDA after the explicit integrator failed must not let an
  // input's exception escape now.
  const std::optional<GeneralizedInputs<double>> tau0 = inputs_at_start(run, summary);
  if (!tau0) return;
  const std::vector<double> yp0 = consistent_derivative(model, run.start.q, run.start.u, *tau0, partition);

  IdaSettings settings;
  settings.rtol = options.rtol;
  settings.atol.assign(dae::kSize, options.atol);
  IdaIntegrator ida(residual, 0.0, y0, yp0, settings);
  ida.set_jacobian([&](double t, double cj, const double* y, const double* yp, double* J) {
    central_difference_jacobian(residual, dae::kSize, t, cj, y, yp, J);
  });
  ida.set_algebraic(algebraic_components(partition));
  ida.set_stop_time(options.duration);
  // The state of the last root functions: IDA evaluates them at every step it takes, at the
  // y it returns, whose tree geometry and G the accepted step below reads again.
  StateOnConstraints at_roots;
  bool at_roots_valid = false;
  ida.set_roots(kRootCount, [&](double t, const double* y, const double*, double* g) {
    const Vector8<double> q = part8(y, dae::kQ), u = part8(y, dae::kU);
    at_roots_valid = false;  // until the state is that of q (a throw leaves it unusable)
    at_roots = state_on_constraints(model, q, u, partition);
    at_roots_valid = true;
    event_functions(options, q[kPhi], state_forces(model, at_roots, run.inputs(t, q, u)).contact, g);
  });

  // Appends the output at t: the interpolant's differential unknowns, with theta_B and the
  // dependent rates solved from them. The interpolant is error-controlled in the differential
  // unknowns only (docs/nonlinear-model.md, "How constraint drift is prevented"): those of the
  // split of the step it interpolates, as the split is re-picked after the step's outputs.
  StateOnConstraints sample;
  auto add_sample = [&](double t, const double* y) {
    Eigen::Vector3d u_I;
    for (int j = 0; j < 3; ++j) u_I[j] = y[dae::kU + partition.independent[j]];
    try {
      state_from_independent(model, part8(y, dae::kQ), u_I, partition, sample);
    } catch (const std::exception& error) {  // a state the model cannot hold between two steps
      record_failure(t, error, summary);
      return;
    }
    append_sample(run, t, sample, result);
  };

  // IDA's state at an accepted step, where its Newton iteration converged: its constraint
  // residuals, and G there for the split of the steps to come.
  // Where the root functions were last evaluated at the same q, to the bit, their tree
  // geometry and G are those computed here (the same operations).
  auto accepted_step = [&](const double* y_step) {
    const Vector8<double> q = part8(y_step, dae::kQ);
    if (at_roots_valid && std::memcmp(at_roots.q.data(), q.data(), sizeof(double) * kCoordinateCount) == 0) {
      record_integrator_residuals(at_roots.tree, at_roots.G, part8(y_step, dae::kU), summary);
      return at_roots.G;
    }
    const TreeState<double> tree = tree_geometry(model, q);
    const ConstraintJacobian<double> G = constraint_jacobian(tree);
    record_integrator_residuals(tree, G, part8(y_step, dae::kU), summary);
    return G;
  };

  // After a step's repeated Newton or error-test failures IDA is started again at its last
  // accepted step (where step() leaves t() and y()), in the split best there without the
  // hysteresis and with y' solved afresh: a new order-one history in a well-conditioned
  // residual. The note says when.
  auto restart_at_last_step = [&] {
    const double t = ida.t();
    const std::vector<double> y(ida.y(), ida.y() + dae::kSize);
    const Vector8<double> q = part8(y.data(), dae::kQ), u = part8(y.data(), dae::kU);
    const SpeedPartition best = best_partition(constraint_jacobian(tree_geometry(model, q)));
    const std::vector<double> yp = consistent_derivative(model, q, u, run.inputs(t, q, u), best);
    if (best.dependent != partition.dependent) {
      partition = best;
      ida.set_algebraic(algebraic_components(partition));
      ++summary.split_changes;
    }
    ida.restart(t, y.data(), yp.data());
    const std::string started = "IDA started again at t = " + format_exact(t) + " s after " + ida.failure_message();
    summary.note += summary.note.empty() ? started : "; " + started;
  };

  add_sample(0.0, ida.y());
  std::vector<double> y_out(dae::kSize);
  const long outputs = output_count(options);
  long k = 1;
  long steps_at_restart = -1;  // a restart that has not yet taken a step gets no other
  while (summary.status == SimulationStatus::completed) {
    if (ida.steps() >= options.max_steps) {
      record_step_budget_spent(options, summary);
      break;
    }
    // Towards the next output, which sizes IDA's first step as it did for a run to it.
    const AdvanceOutcome outcome = ida.step(output_time(options, k));
    double t_now = ida.t();
    try {
      if (outcome == AdvanceOutcome::failed) {
        if (!ida.failed_to_converge() || ida.steps() == steps_at_restart) {
          summary.status = SimulationStatus::failed;
          summary.message = ida.failure_message();
          break;
        }
        steps_at_restart = ida.steps();
        restart_at_last_step();
        continue;
      }
      const bool at_root = outcome == AdvanceOutcome::root;
      // The output times this step passed (an event's time ends the samples).
      for (; k <= outputs && summary.status == SimulationStatus::completed; ++k) {
        const double t_out = output_time(options, k);
        if (t_out > ida.t() || (at_root && t_out == ida.t())) break;
        t_now = t_out;
        ida.interpolate(t_out, y_out.data());
        add_sample(t_out, y_out.data());
      }
      t_now = ida.t();
      if (summary.status != SimulationStatus::completed) break;  // a sample ended the run
      if (at_root) {
        add_sample(ida.t(), ida.y());
        ida.interpolate(ida.step_time(), y_out.data());
        accepted_step(y_out.data());
        record_fall(ida.roots_found(), options.fall_limit, ida.t(), summary);
        break;
      }
      const ConstraintJacobian<double> G = accepted_step(ida.y());
      if (k > outputs) break;  // the last output is the duration, where the stop time ends the steps
      // The split re-picked after every step, so that it follows the motion: a steer swinging
      // through crosswise turns a split's block singular within a few hundredths of a second
      // (docs/nonlinear-model.md, "The split of the rates").
      if (update_partition(G, partition)) {
        ida.set_algebraic(algebraic_components(partition));
        ++summary.split_changes;
      }
    } catch (const std::exception& error) {  // outside IDA's callbacks: a state the model cannot hold
      record_failure(t_now, error, summary);
      break;
    }
  }
  summary.steps = ida.steps();
}

}  // namespace whipple::detail
