// Numerical linearization of the nonlinear Whipple bicycle: the Jacobian of the
// accelerations that the constrained Newton-Euler equations give at a state (eom.hpp, with
// the pitch and the dependent rates solved from the constraints), by central finite
// differences with Richardson extrapolation or by forward-mode automatic differentiation
// (ceres::Jet) of the same templated code. Never calls the analytic linear model.
//
// Variables: the seven free coordinates, the three independent speeds and the lean and steer
// torques; outputs: the accelerations of the three independent coordinates phi, delta,
// theta_R. Their lateral block gives x' = A x + B u for x = (phi, delta, phi', delta') and
// u = (T_phi, T_delta) at fixed forward speed; the rest shows the coupling to the ignorable
// coordinates and to the speed (section 4(c)).
#pragma once

#include <array>

#include <Eigen/Core>

#include "whipple/nonlinear/eom.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple {

/// Index of each variable of the linearization: EomCoordinates, then EomSpeeds, then inputs
/// (the indices of eom.hpp, offset).
enum LinearizationVariable : int {
  kLinXP = kEomXP,
  kLinYP = kEomYP,
  kLinPsi = kEomPsi,
  kLinPhi = kEomPhi,
  kLinDelta = kEomDelta,
  kLinThetaR = kEomThetaR,
  kLinThetaF = kEomThetaF,  // coordinates
  kLinPhiDot = 7 + kEomPhiDot,
  kLinDeltaDot = 7 + kEomDeltaDot,
  kLinThetaRDot = 7 + kEomThetaRDot,  // speeds
  kLinTPhi = 10,
  kLinTDelta = 11,  // inputs
};
inline constexpr int kLinearizationVariableCount = 12;

/// Index of each output: the accelerations of the independent coordinates, as EomSpeed.
enum LinearizationOutput : int {
  kLinPhiDDot = kEomPhiDot,
  kLinDeltaDDot = kEomDeltaDot,
  kLinThetaRDDot = kEomThetaRDot
};

/// Where to linearize: coordinates, speeds and inputs (T_thetaR is held at its value).
struct OperatingPoint {
  EomCoordinates<double> coordinates = EomCoordinates<double>::Zero();
  EomSpeeds<double> speeds = EomSpeeds<double>::Zero();
  GeneralizedInputs<double> inputs{};
};

/// Upright straight running at forward speed v [m/s]: every coordinate 0, no inputs, and
/// dtheta_R/dt = -v / rR (v = -rR dtheta_R/dt, section 4(c)).
OperatingPoint upright_straight_running(const WhippleModel& model, double v);

enum class DifferentiationMethod {
  finite_differences,  ///< central differences with one Richardson extrapolation
  automatic,           ///< forward-mode ceres::Jet, exact to round-off
};

/// d(phi'', delta'', theta_R'') / d(variables), columns ordered by LinearizationVariable.
using AccelerationJacobian = Eigen::Matrix<double, 3, kLinearizationVariableCount>;

/// The Jacobian with respect to all twelve variables at `point`.
/// @throws NoConfigurationError, NonlinearModelError as equations_of_motion does
AccelerationJacobian acceleration_jacobian(const WhippleModel& model, const OperatingPoint& point,
                                           DifferentiationMethod method);

/// x' = A x + B u for x = (phi, delta, phi', delta'), u = (T_phi, T_delta), forward speed
/// (dtheta_R/dt) and the ignorable coordinates held at the operating point's values.
struct LateralStateSpace {
  Eigen::Matrix4d A;              ///< state matrix [1/s, 1/s^2]
  Eigen::Matrix<double, 4, 2> B;  ///< input matrix [1/(kg m^2)]
};

/// A and B at `point`, differentiating with respect to the six lateral variables only (the
/// cheap path: a 6-wide Jet, or 24 evaluations for finite differences).
/// @throws NoConfigurationError, NonlinearModelError as equations_of_motion does
LateralStateSpace linearize(const WhippleModel& model, const OperatingPoint& point, DifferentiationMethod method);

/// The variables of the linearization about a steady motion (a steady turn, upright straight
/// running), where the ignorable coordinates drop out: lean, steer, their rates, the rear
/// wheel rate, and the steer torque.
inline constexpr std::array<int, 6> kSteadyMotionVariables = {kLinPhi,      kLinDelta,     kLinPhiDot,
                                                              kLinDeltaDot, kLinThetaRDot, kLinTDelta};

/// d(phi'', delta'', theta_R'') / d(kSteadyMotionVariables) at `point` (a 6-wide Jet, or 24
/// evaluations for finite differences).
/// @throws NoConfigurationError, NonlinearModelError as equations_of_motion does
Eigen::Matrix<double, 3, 6> steady_motion_jacobian(const WhippleModel& model, const OperatingPoint& point,
                                                   DifferentiationMethod method);

/// A and B from the lateral rows and columns of a full Jacobian.
LateralStateSpace lateral_state_space(const AccelerationJacobian& jacobian);

/// The largest coupling that section 4(c) says vanishes at upright straight running: the
/// lateral accelerations' dependence on the ignorable coordinates (x_P, y_P, psi, theta_R,
/// theta_F) and on the speed dtheta_R/dt, and the dependence of the speed's acceleration
/// theta_R'' on every variable. Dimensionless: an entry for a lean/steer torque is divided by
/// the largest entry of B's lower half, any other by the largest entry of A's lower half
/// (angles in rad; x_P and y_P first multiplied by the wheel base w, to make them angles), so
/// 1e-10 means "1e-10 of the lateral dynamics".
double max_coupling_to_ignorable(const AccelerationJacobian& jacobian, const WhippleModel& model);

}  // namespace whipple
