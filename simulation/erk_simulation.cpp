// The explicit run (DOP853, erk_integrator.hpp): the ODE in the independent coordinates and
// speeds (ode_model.hpp), its rate split re-picked after every step (generalized coordinate
// partitioning), samples from the method's dense output inside each step.
#include <vector>

#include "ode_model.hpp"
#include "simulation_run.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/integrators/erk_integrator.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple::detail {

void run_erk(const RunSetup& run, SimulationResult& result) {
  const SimulationOptions& options = run.options;
  SimulationSummary& summary = result.summary;
  ode::OdeModel ode(run.model, best_partition(run.start_G, PitchRate::dependent), run.start.q[kThetaB],
                    [&](double t, const Vector8<double>& q, const Vector8<double>& u) { return run.inputs(t, q, u); });
  const ode::Vector x0 = ode.pack(run.start.q, run.start.u);

  ErkSettings settings;
  settings.rtol = options.rtol;
  settings.atol.assign(ode::kSize, options.atol);
  // A stage that leaves the configurations the model can hold (a lean past pi/2, a steer the
  // front wheel cannot follow) comes from a too-long step, not from the motion, which ends at
  // the fall limit first: the step is tried again shorter.
  auto derivative = [&](double t, const double* x, double* x_dot) {
    try {
      ode.derivative(t, x, x_dot);
    } catch (const NoConfigurationError& error) {
      throw RecoverableCallbackError(error.what());
    }
  };
  ErkIntegrator erk(derivative, 0.0, std::vector<double>(x0.begin(), x0.end()), settings);
  erk.set_stop_time(options.duration);
  erk.set_roots(kRootCount, [&](double t, const double* x, double* g) {
    const ode::Evaluation& e = ode.evaluate(t, x);  // at the step's end, kept for the run's checks
    event_functions(options, e.state.q[kPhi], state_forces(run.model, e.state, e.u_dot, e.tau).contact, g);
  });

  // The samples of x, a state on the constraints by construction (no projection).
  auto add_sample = [&](double t, const double* x) { append_sample(run, t, ode.unpack(x), result); };

  add_sample(0.0, erk.y());
  long k = 1;
  const long outputs = output_count(options);
  ode::Vector x;
  while (summary.status == SimulationStatus::completed) {
    if (erk.steps() >= options.max_steps) {
      record_step_budget_spent(options, summary);
      break;
    }
    const AdvanceOutcome outcome = erk.step();
    if (outcome == AdvanceOutcome::failed) {
      summary.status = SimulationStatus::failed;
      summary.message = erk.failure_message();
      break;
    }
    const bool at_root = outcome == AdvanceOutcome::root;
    // Outside the step a state the model cannot solve or an input that throws (at the step's
    // end or an interpolated output) fails the run as it does inside it.
    double t_now = erk.t();
    try {
      // The step's end, evaluated for the root functions; a copy, as the dense output's extra
      // stages replace the kept evaluations.
      const StateOnConstraints step_state = ode.evaluate(erk.t(), erk.y()).state;
      // The output times this step passed (an event's time ends the samples).
      for (; k <= outputs && summary.status == SimulationStatus::completed; ++k) {
        const double t_out = output_time(options, k);
        if (t_out > erk.t() || (at_root && t_out == erk.t())) break;
        t_now = t_out;
        if (t_out == erk.t()) {
          append_sample(run, t_out, step_state, result);
        } else {
          erk.interpolate(t_out, x.data());
          add_sample(t_out, x.data());
        }
      }
      t_now = erk.t();
      record_integrator_residuals(step_state.tree, step_state.G, step_state.u, summary);
      if (at_root) {
        append_sample(run, erk.t(), step_state, result);
        record_fall(erk.roots_found(), options.fall_limit, erk.t(), summary);
        break;
      }
      if (k > outputs) break;  // the last output is the duration, where the stop time ends the steps
      SpeedPartition partition = ode.partition();
      if (update_partition(step_state.G, partition, PitchRate::dependent)) {
        ode.set_partition(partition);
        const ode::Vector x_new = ode.pack(step_state.q, step_state.u);
        erk.reset(x_new.data());
        ++summary.split_changes;
      }
    } catch (const std::exception& error) {
      record_failure(t_now, error, summary);
      break;
    }
  }
  summary.steps = erk.steps();
}

}  // namespace whipple::detail
