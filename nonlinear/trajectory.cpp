#include "nonlinear/trajectory.hpp"

#include <cmath>

namespace whipple {

TrajectorySample make_sample(const WhippleModel& model, double t, const Vector8<double>& q,
                             const Vector8<double>& u, const Vector8<double>& u_dot,
                             const Eigen::Matrix<double, 5, 1>& lambda) {
  const TreeState<double> state = tree_state(model, q, u);
  const DynamicsTerms<double> terms = dynamics_terms(model, state, GeneralizedInputs<double>{});
  const Energy<double> e = energy(model, state, u);
  const ConstraintVector<double> contact_velocity = terms.G * u;

  TrajectorySample s;
  s.t = t;
  s.q = q;
  s.u = u;
  s.v = -model.geometry().rR * u[kThetaR];  // v = -rR dtheta_R/dt (section 3(b))
  s.phi_ddot = u_dot[kPhi];
  s.delta_ddot = u_dot[kDelta];
  s.contact = contact_forces(model, state, u_dot, lambda);
  s.kinetic = e.kinetic;
  s.potential = e.potential;
  s.total = e.total();
  s.holonomic_residual = std::abs(terms.Phi);
  s.nonholonomic_residual = contact_velocity.tail<4>().cwiseAbs().maxCoeff();
  s.vertical_velocity_residual = std::abs(contact_velocity[0]);
  return s;
}

}  // namespace whipple
