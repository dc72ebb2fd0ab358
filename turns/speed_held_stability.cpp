#include "whipple/turns/speed_held_stability.hpp"

#include <Eigen/Eigenvalues>

#include "eigenvalue_order.hpp"
#include "turn_jacobian.hpp"
#include "whipple/common/check.hpp"
#include "whipple/nonlinear/eom.hpp"

namespace whipple {

Eigen::Vector3d drive_torque_response(const WhippleModel& model, const SteadyTurn& turn) {
  BicycleParameters weightless = model.parameters();
  weightless.g = 0.0;  // at rest and without gravity only the unit torque accelerates it
  Vector8<double> q = Vector8<double>::Zero();
  q[kPhi] = turn.phi;
  q[kThetaB] = turn.theta_B;
  q[kDelta] = turn.delta;
  const EquationsOfMotion<double> eom = equations_of_motion_on_constraint(
      WhippleModel(weightless), q, EomSpeeds<double>(0.0, 0.0, 0.0), GeneralizedInputs<double>{0.0, 0.0, 1.0});
  return {eom.u_dot[kPhi], eom.u_dot[kDelta], eom.u_dot[kThetaR]};
}

SpeedHeldStability speed_held_stability(const WhippleModel& model, const SteadyTurn& turn,
                                        DifferentiationMethod method) {
  const Eigen::Matrix<double, 3, 6> J = turn_jacobian(model, turn, method);
  const Eigen::Vector3d g = drive_torque_response(model, turn);

  SpeedHeldStability s;
  s.T_thetaR = -turn.accelerations[2] / g[2];  // theta_R'' + g_3 T_thetaR = 0
  s.A.setZero();
  s.A(0, 2) = 1.0;  // d phi / dt = phi_dot
  s.A(1, 3) = 1.0;  // d delta / dt = delta_dot
  // The held lateral accelerations f_12 - g_12 f_3 / g_3 differentiated in (phi, delta,
  // phi_dot, delta_dot): J's first four columns, theta_R'' eliminated.
  s.A.bottomRows<2>() = J.topLeftCorner<2, 4>() - g.head<2>() * J.block<1, 4>(2, 0) / g[2];

  const Eigen::EigenSolver<Eigen::Matrix4d> eigen(s.A, false);
  WHIPPLE_THROW_UNLESS(eigen.info() == Eigen::Success,
                       "the eigenvalues of the speed-held linearization about the turn did not converge");
  for (int i = 0; i < 4; ++i) s.eigenvalues[i] = eigen.eigenvalues()[i];
  sort_eigenvalues(s.eigenvalues);
  s.stable = all_decay(s.eigenvalues);
  return s;
}

}  // namespace whipple
