#include "whipple/nonlinear/trajectory.hpp"

#include <cmath>

#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {

TrajectorySample make_sample(const WhippleModel& model, double t, const Vector8<double>& q,
                             const Vector8<double>& u, const GeneralizedInputs<double>& tau,
                             const SpeedPartition& partition) {
  const TreeState<double> state = tree_state(model, q, u);
  const DynamicsTerms<double> terms = dynamics_terms(model, state, tau);
  const Energy<double> e = energy(model, state, u);
  const ConstraintVector<double> contact_velocity = terms.G * u;

  const auto solved = constrained_accelerations(model, state, terms, partition);
  if (!solved) {
    throw NoConfigurationError("at t = " + format_exact(t) +
                               " s the contact constraints are degenerate (the front axle is "
                               "vertical or the mass matrix singular on the allowed motions)");
  }
  const Vector8<double>& u_dot = solved->u_dot;

  TrajectorySample s;
  s.t = t;
  s.q = q;
  s.u = u;
  s.v = -model.geometry().rR * u[kThetaR];  // v = -rR dtheta_R/dt (section 3(b))
  s.phi_ddot = u_dot[kPhi];
  s.delta_ddot = u_dot[kDelta];
  s.contact = contact_forces(model, state, u_dot, solved->lambda);
  s.kinetic = e.kinetic;
  s.potential = e.potential;
  s.total = e.total();
  s.holonomic_residual = std::abs(terms.Phi);
  s.nonholonomic_residual = contact_velocity.tail<4>().cwiseAbs().maxCoeff();
  s.vertical_velocity_residual = std::abs(contact_velocity[0]);
  return s;
}

}  // namespace whipple
