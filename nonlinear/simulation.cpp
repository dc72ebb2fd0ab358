#include "nonlinear/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <sstream>

#include "nonlinear/constraint_projection.hpp"
#include "nonlinear/dae_jacobian.hpp"
#include "nonlinear/dae_residual.hpp"
#include "nonlinear/ida_integrator.hpp"
#include "nonlinear/model_errors.hpp"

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

/// Copies of the parts of IDA's y or y' (see nonlinear/dae_layout.hpp).
Vector8<double> part8(const double* y, int first) { return Eigen::Map<const Vector8<double>>(y + first); }
ConstraintVector<double> multipliers(const double* y) {
  return Eigen::Map<const ConstraintVector<double>>(y + dae::kLambda);
}

double evaluate(const InputFunction& input, double t, const Vector8<double>& q,
                const Vector8<double>& u) {
  return input ? input(t, q, u) : 0.0;
}

/// Root functions: 0, 1: the fall limit on either side; 2, 3: rear and front normal force.
enum Root : int { kLeanRight, kLeanLeft, kRearNormal, kFrontNormal, kRootCount };

std::string format_time(double t) {
  std::ostringstream text;
  text.precision(17);
  text << t;
  return text.str();
}

std::string fall_message(const std::vector<int>& found, double fall_limit, double t) {
  const std::string at = " at t = " + format_time(t) + " s";
  if (found[kLeanRight] != 0 || found[kLeanLeft] != 0)
    return "|phi| passed the fall limit " + format_time(fall_limit) + " rad" + at;
  if (found[kRearNormal] != 0) return "the rear wheel's normal force turned negative" + at;
  return "the front wheel's normal force turned negative" + at;
}

/// IDA's tolerances for the GGL form. The error test covers q and u only (the multipliers
/// are algebraic and excluded by IDASetSuppressAlg); atol of the multipliers enters only
/// IDA's Newton convergence test, which weighs every component.
IdaSettings ida_settings(const SimulationOptions& options, const WhippleModel& model) {
  IdaSettings settings;
  settings.rtol = options.rtol;
  settings.atol.assign(dae::kSize, options.atol);
  // The contact forces lambda are index-2 variables: the iteration matrix of an index-2 DAE
  // has a condition of order 1/h^2, so at the small steps of the start their Newton
  // corrections are rounding noise far above atol, the convergence test fails on that
  // noise and IDA cuts h until it gives up (measured: lean 0.05 rad at rtol 1e-10, atol
  // 1e-12). They are weighed with 1e-3 of the weight m_T g instead; their convergence is
  // still measured through u, which they drive (r_u = M u' - f - G^T lambda).
  const double weight = model.geometry().mT * model.geometry().g;
  for (int i = dae::kLambda; i < dae::kMu; ++i) settings.atol[i] = 1e-3 * std::max(weight, 1.0);
  return settings;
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
  DaeForm form = DaeForm::index1_for_initialization;  // for IDACalcIC, then index 2
  auto residual = [&](double t, const double* y, const double* yp, double* r) {
    const Eigen::Map<const dae::Vector<double>> y_map(y), yp_map(yp);
    Eigen::Map<dae::Vector<double>> r_map(r);
    r_map = dae_residual<double>(model, y_map, yp_map, inputs(t, part8(y, dae::kQ), part8(y, dae::kU)), form);
  };

  std::vector<double> y0(dae::kSize, 0.0), yp0(dae::kSize, 0.0);
  std::copy(start.q.begin(), start.q.end(), y0.begin() + dae::kQ);
  std::copy(start.u.begin(), start.u.end(), y0.begin() + dae::kU);
  std::copy(start.u.begin(), start.u.end(), yp0.begin() + dae::kQ);  // q' = u (mu = 0)
  std::vector<bool> differential(dae::kSize, true);
  std::fill(differential.begin() + dae::kLambda, differential.end(), false);

  IdaIntegrator ida(residual, 0.0, y0, yp0, differential, ida_settings(options, model));
  ida.set_jacobian([&](double t, double cj, const double* y, const double* yp, double* J) {
    central_difference_jacobian(residual, dae::kSize, t, cj, y, yp, J);
  });
  SimulationResult result;
  SimulationSummary& summary = result.summary;
  Trajectory& trajectory = result.trajectory;
  // Appends the output at t, projected onto the constraints (constraint_projection.hpp). An
  // input that throws here fails the run as it does inside IDA; the sample is then left out.
  auto add_sample = [&](double t, const double* y, const double* yp) {
    Vector8<double> q = part8(y, dae::kQ), u = part8(y, dae::kU);
    const DynamicsTerms<double> unprojected = dynamics_terms(model, q, u, GeneralizedInputs<double>{});
    summary.max_integrator_holonomic_residual =
        std::max(summary.max_integrator_holonomic_residual, std::abs(unprojected.Phi));
    summary.max_integrator_nonholonomic_residual = std::max(
        summary.max_integrator_nonholonomic_residual, (unprojected.G * u).cwiseAbs().maxCoeff());
    project_onto_constraints(model, q, u);
    GeneralizedInputs<double> tau;
    try {
      tau = inputs(t, q, u);
    } catch (const std::exception& error) {
      if (summary.status == SimulationStatus::completed) {  // keep the first failure's message
        summary.status = SimulationStatus::failed;
        summary.message = "an input threw at t = " + format_time(t) + " s: " + error.what();
      }
      return;
    }
    trajectory.push_back(make_sample(model, t, q, u, tau, part8(yp, dae::kU), multipliers(y)));
  };

  // IDACalcIC computes lambda, mu (= 0) and y' = (u, u') at the given consistent (q, u).
  // If it fails the run has failed at t = 0; the initial sample needs only (q, u).
  try {
    ida.correct_initial_conditions(std::min(options.output_step, options.duration));
  } catch (const SundialsError& error) {
    summary.status = SimulationStatus::failed;
    summary.message = error.what();
  }
  form = DaeForm::stabilized_index2;
  ida.set_stop_time(options.duration);
  ida.set_roots(kRootCount, [&](double, const double* y, const double* yp, double* g) {
    const double phi = y[dae::kQ + kPhi];
    g[kLeanRight] = options.fall_limit - phi;
    g[kLeanLeft] = options.fall_limit + phi;
    const ContactForces<double> forces = contact_forces(
        model, part8(y, dae::kQ), part8(y, dae::kU), part8(yp, dae::kU), multipliers(y));
    g[kRearNormal] = forces.rear.normal;
    g[kFrontNormal] = forces.front.normal;
  });

  add_sample(0.0, ida.y(), ida.yp());
  // Output times k * output_step; the last is the duration itself.
  const auto intervals = static_cast<long>(std::ceil(options.duration / options.output_step * (1.0 - 1e-12)));
  for (long k = 1; k <= intervals && summary.status == SimulationStatus::completed; ++k) {
    const double t_out = std::min(static_cast<double>(k) * options.output_step, options.duration);
    const AdvanceOutcome outcome = ida.advance(t_out);
    if (outcome == AdvanceOutcome::failed) {
      summary.status = SimulationStatus::failed;
      summary.message = ida.failure_message();
      break;
    }
    add_sample(ida.t(), ida.y(), ida.yp());
    if (outcome == AdvanceOutcome::root && summary.status == SimulationStatus::completed) {
      summary.status = SimulationStatus::fell;
      summary.message = fall_message(ida.roots_found(), options.fall_limit, ida.t());
      break;
    }
  }
  if (summary.status == SimulationStatus::completed)
    summary.message = "reached the duration " + format_time(options.duration) + " s";

  summary.steps = ida.steps();
  if (trajectory.empty()) return result;  // an input threw at t = 0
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
  summary.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return result;
}

}  // namespace whipple
