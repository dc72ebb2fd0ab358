// The configuration coordinates q and their rates u = dq/dt of the nonlinear Whipple
// bicycle (section 3(b), Figure 2), in this fixed order. All eight rates are kept as
// unknowns: no fixed choice of independent speeds (docs/nonlinear-model.md).
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

namespace whipple {

/// Index of each coordinate in q (and of its rate in u). Paper signs (SAE: x forward, y right,
/// z down): yaw psi about N z, lean phi about the yawed x axis (right positive), pitch theta_B
/// about the leaned y axis (0 upright), steer delta about the steer axis (right turn
/// positive), wheel rotations theta_R, theta_F about the axles (forward motion: dtheta/dt < 0).
enum Coordinate : int {
  kXP = 0,      ///< x_P: rear contact P, N x [m]
  kYP = 1,      ///< y_P: rear contact P, N y [m]
  kPsi = 2,     ///< psi: yaw [rad]
  kPhi = 3,     ///< phi: lean [rad]
  kThetaB = 4,  ///< theta_B: rear frame pitch [rad]
  kDelta = 5,   ///< delta: steer [rad]
  kThetaR = 6,  ///< theta_R: rear wheel rotation relative to the rear frame [rad]
  kThetaF = 7,  ///< theta_F: front wheel rotation relative to the front frame [rad]
};

/// Number of coordinates (and of rates).
inline constexpr int kCoordinateCount = 8;

/// The coordinates' names as in the JSON/CSV outputs, indexed by Coordinate.
inline constexpr std::array<std::string_view, kCoordinateCount> kCoordinateNames = {
    "x_P", "y_P", "psi", "phi", "theta_B", "delta", "theta_R", "theta_F"};

/// The seven coordinates other than theta_B (which the holonomic constraint gives), in this
/// order: the free coordinates of the equations of motion (eom.hpp) and of the explicit
/// integrator's state.
inline constexpr std::array<int, 7> kFreeCoordinates = {kXP, kYP, kPsi, kPhi, kDelta, kThetaR, kThetaF};

/// Eight coordinates, rates or accelerations, ordered by Coordinate.
template <class T>
using Vector8 = Eigen::Matrix<T, kCoordinateCount, 1>;

}  // namespace whipple
