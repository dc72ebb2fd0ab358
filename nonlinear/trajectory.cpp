#include "whipple/nonlinear/trajectory.hpp"

#include <cmath>

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {

StateForces state_forces(const WhippleModel& model, const TreeState<double>& state,
                         const ConstraintJacobian<double>& G, const GeneralizedInputs<double>& tau,
                         const SpeedPartition& partition) {
  const auto solved = constrained_accelerations(model, state, G, tau, partition);
  if (!solved) {
    // With the split's block of G regular, G has full row rank and what failed is N^T M N: an
    // allowed motion without kinetic energy, a property of the bicycle, not of the state.
    if (AllowedMotions(G, partition).regular()) throw singular_mass_error();
    throw NoConfigurationError("the contact constraints are degenerate (the front axle is vertical)");
  }
  return {solved->u_dot, contact_forces(model, state, solved->u_dot, solved->lambda)};
}

StateForces state_forces(const WhippleModel& model, const Vector8<double>& q, const Vector8<double>& u,
                         const GeneralizedInputs<double>& tau, const SpeedPartition& partition) {
  const TreeState<double> state = tree_state(model, q, u);
  return state_forces(model, state, constraint_jacobian(state.pose, state.Jw, state.p_CF), tau, partition);
}

TrajectorySample make_sample(const WhippleModel& model, double t, const Vector8<double>& q,
                             const Vector8<double>& u, const GeneralizedInputs<double>& tau,
                             const SpeedPartition& partition) {
  const TreeState<double> state = tree_state(model, q, u);
  const ConstraintJacobian<double> G = constraint_jacobian(state.pose, state.Jw, state.p_CF);
  const Energy<double> e = energy(model, state, u);
  const ConstraintVector<double> contact_velocity = G * u;

  const StateForces forces = state_forces(model, state, G, tau, partition);

  TrajectorySample s;
  s.t = t;
  s.q = q;
  s.u = u;
  s.v = -model.geometry().rR * u[kThetaR];  // v = -rR dtheta_R/dt (section 3(b))
  s.phi_ddot = forces.u_dot[kPhi];
  s.delta_ddot = forces.u_dot[kDelta];
  s.inputs = tau;
  s.contact = forces.contact;
  s.kinetic = e.kinetic;
  s.potential = e.potential;
  s.total = e.total();
  s.holonomic_residual = std::abs(state.p_CF[2]);  // Phi: the front contact's height
  s.nonholonomic_residual = contact_velocity.tail<4>().cwiseAbs().maxCoeff();
  s.vertical_velocity_residual = std::abs(contact_velocity[0]);
  return s;
}

}  // namespace whipple
