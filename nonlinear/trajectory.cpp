#include "nonlinear/trajectory.hpp"

#include <cmath>

#include "nonlinear/eom_linear_solve.hpp"

namespace whipple {

TrajectorySample make_sample(const WhippleModel& model, double t, const Vector8<double>& q,
                             const Vector8<double>& u, const GeneralizedInputs<double>& tau,
                             const Vector8<double>& u_dot_ida,
                             const ConstraintVector<double>& lambda_ida) {
  const TreeState<double> state = tree_state(model, q, u);
  const DynamicsTerms<double> terms = dynamics_terms(model, state, tau);
  const Energy<double> e = energy(model, state, u);
  const ConstraintVector<double> contact_velocity = terms.G * u;

  // [M G^T; G 0] [u'; -lambda] = [f; -G_dot u] (eom.hpp).
  Eigen::Matrix<double, 13, 13> A;
  A << terms.M, terms.G.transpose(), terms.G, Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 13, 1> b;
  b << terms.f, -constraint_bias(model, state.pose, state.motion, state.front);
  const auto x = detail::solve_dense<13>(A, b);
  const Vector8<double> u_dot = x ? Vector8<double>(x->head<8>()) : u_dot_ida;
  const ConstraintVector<double> lambda = x ? ConstraintVector<double>(-x->tail<5>()) : lambda_ida;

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
