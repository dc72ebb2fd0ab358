// The linearization about a steady turn with the speed held: a rear drive torque T_thetaR
// keeps dtheta_R/dt at the turn's value, so theta_R'' = 0 is imposed and the rear-wheel rate
// leaves the state, x = (phi, delta, phi_dot, delta_dot). The accelerations are affine in the
// drive torque, u' = f(x) + g T_thetaR with g the response to a unit torque (the inverse of the
// mass matrix on the allowed motions applied to T_thetaR's generalized force; it depends on
// the configuration only), so the torque that holds theta_R'' = 0 is T_thetaR(x) = -f_3(x) / g_3
// and the held lateral accelerations are f_12 - g_12 f_3 / g_3, whose Jacobian is the Schur
// complement J_12 - g_12 J_3 / g_3 of the steady-motion Jacobian (nonlinear/linearization.hpp).
#pragma once

#include <array>
#include <complex>

#include <Eigen/Core>

#include "whipple/nonlinear/linearization.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/turns/steady_turn.hpp"

namespace whipple {

/// Which quantity the rider holds while the turn's stability is judged.
enum class HeldQuantity {
  steer_torque,  ///< T_delta held, the speed free: TurnStability's five states
  speed,         ///< dtheta_R/dt held by the rear drive torque: four states
};

/// The linearization about a turn in x = (phi, delta, phi_dot, delta_dot) at held dtheta_R/dt.
struct SpeedHeldStability {
  Eigen::Matrix4d A;  ///< x' = A x [1/s, 1/s^2]
  /// The rear drive torque that holds theta_R'' = 0 at the turn [N m]: 0 up to rounding, since
  /// a steady turn conserves the energy without it (turn_equations.hpp).
  double T_thetaR{};
  /// By decreasing real part, a complex pair's positive imaginary part first.
  std::array<std::complex<double>, 4> eigenvalues;
  bool stable{};  ///< every eigenvalue has a negative real part
};

/// d(phi'', delta'', theta_R'') / d T_thetaR at the turn's configuration [1/(kg m^2)]: the
/// accelerations of the same bicycle without gravity, at rest, under a unit drive torque.
Eigen::Vector3d drive_torque_response(const WhippleModel& model, const SteadyTurn& turn);

/// The linearization about `turn` with the speed held, by `method`.
SpeedHeldStability speed_held_stability(const WhippleModel& model, const SteadyTurn& turn,
                                        DifferentiationMethod method);

}  // namespace whipple
