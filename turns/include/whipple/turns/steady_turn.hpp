// A steady turn of the nonlinear Whipple bicycle (turn_equations.hpp) with everything a user
// asks of it: its rates, the radius of the rear contact's circle, the steer torque it needs,
// the contact forces and the eigenvalues of the linearization about it (turn_stability.hpp).
#pragma once

#include <array>
#include <complex>

#include <Eigen/Core>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/linearization.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple {

/// The linearization about a steady turn in the state (phi, delta, phi_dot, delta_dot,
/// dtheta_R/dt), the ignorable coordinates x_P, y_P, psi, theta_R, theta_F dropped.
struct TurnStability {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();  ///< x' = A x [1/s, 1/s^2]
  /// The eigenvalue whose eigenvector is the tangent of the family of neighbouring turns at
  /// the same steer torque: zero in exact arithmetic (its size is the linearization's error).
  std::complex<double> family_eigenvalue;
  /// |cos| of the angle between that eigenvector and the family's tangent (1: parallel).
  double family_alignment{};
  /// The other four, by decreasing real part, a complex pair's positive imaginary part first.
  std::array<std::complex<double>, 4> eigenvalues;
  bool stable{};  ///< every one of the four has a negative real part
};

/// One steady turn.
struct SteadyTurn {
  double phi{};                          ///< lean [rad]
  double delta{};                        ///< steer [rad]
  double theta_B{};                      ///< rear frame pitch [rad]
  double v{};                            ///< forward speed -rR dtheta_R/dt [m/s]
  double theta_R_dot{};                  ///< rear wheel rate [rad/s]
  double theta_F_dot{};                  ///< front wheel rate [rad/s]
  double psi_dot{};                      ///< yaw rate [rad/s] (positive: turning right)
  double radius{};                       ///< radius of the rear contact's circle [m]; infinite when psi_dot = 0
  double T_delta{};                      ///< steer torque that holds the turn [N m]
  ContactForces<double> contact_forces;  ///< in each wheel's heading frame [N]
  /// Both normal forces are non-negative. The model holds both wheels on the ground (its
  /// contacts pull as well as push); a turn where one is negative would lift that wheel.
  bool on_the_ground{};
  /// (phi'', delta'', theta_R'') of the equations of motion at the turn: zero up to rounding.
  Eigen::Vector3d accelerations = Eigen::Vector3d::Zero();
  TurnStability stability;
};

/// The turn at (phi, delta) with speed v and steer torque T_delta (which must hold it: the
/// caller solved for them), with its linearization by `method`.
/// @throws NoConfigurationError as equations_of_motion does.
SteadyTurn steady_turn(const WhippleModel& model, double phi, double delta, double v, double T_delta,
                       DifferentiationMethod method = DifferentiationMethod::automatic);

/// The same turn without its linearization (`stability` left empty), for a caller that judges
/// its stability otherwise (stability_map.hpp's held quantities).
/// @throws NoConfigurationError as equations_of_motion does.
SteadyTurn steady_turn_state(const WhippleModel& model, double phi, double delta, double v, double T_delta);

/// The linearization about the state of a turn, by `method`.
TurnStability turn_stability(const WhippleModel& model, const SteadyTurn& turn, DifferentiationMethod method);

}  // namespace whipple
