// The intermediate quantities and matrix entries of Appendix A of Meijaard, Papadopoulos,
// Ruina and Schwab (2007), (A 1)-(A 27), computed from the 25 design parameters. They are
// exposed one by one because other code needs them: the static normal forces
// (m_T g x_T / w), the gyrostatic coefficients, and the nonlinear model's cross-checks.
#pragma once

#include <Eigen/Core>

#include "whipple/core/parameters.hpp"

namespace whipple {

/// Every quantity Appendix A defines, named after the paper's symbols (SI units). Subscripts:
/// T the total system, A the front assembly (front frame H plus front wheel F), R and F the
/// wheels. Moments about the rear contact P unless said otherwise; global axes (SAE).
struct AppendixA {
  double mT{};    ///< (A 1) total mass [kg]
  double xT{};    ///< (A 2) total mass centre, x [m]
  double zT{};    ///< (A 3) total mass centre, z [m]
  double ITxx{};  ///< (A 4) total moment of inertia about the x axis through P [kg m^2]
  double ITxz{};  ///< (A 5) total product of inertia, xz, about P [kg m^2]
  double IRzz{};  ///< (A 6) rear wheel moment about z, = IRxx (axisymmetric) [kg m^2]
  double IFzz{};  ///< (A 6) front wheel moment about z, = IFxx (axisymmetric) [kg m^2]
  double ITzz{};  ///< (A 7) total moment of inertia about the z axis through P [kg m^2]
  double mA{};    ///< (A 8) front assembly mass [kg]
  double xA{};    ///< (A 9) front assembly mass centre, x [m]
  double zA{};    ///< (A 9) front assembly mass centre, z [m]
  double IAxx{};  ///< (A 10) front assembly moment about x through its mass centre [kg m^2]
  double IAxz{};  ///< (A 11) front assembly product of inertia, xz, about its mass centre [kg m^2]
  double IAzz{};  ///< (A 12) front assembly moment about z through its mass centre [kg m^2]
  double uA{};    ///< (A 13) perpendicular distance of the front assembly's mass centre ahead
                  ///< of the steer axis [m]
  double IAll{};  ///< (A 14) front assembly moment about the steer axis [kg m^2]
  double IAlx{};  ///< (A 15) front assembly product of inertia, steer axis and x [kg m^2]
  double IAlz{};  ///< (A 16) front assembly product of inertia, steer axis and z [kg m^2]
  double mu{};    ///< (A 17) mechanical trail over wheel base, (c / w) cos(lambda) [-]
  double SR{};    ///< (A 18) rear gyrostatic coefficient IRyy / rR [kg m]
  double SF{};    ///< (A 18) front gyrostatic coefficient IFyy / rF [kg m]
  double ST{};    ///< (A 18) SR + SF [kg m]
  double SA{};    ///< (A 19) static moment mA uA + mu mT xT [kg m]

  Eigen::Matrix2d M;   ///< (A 20)-(A 21) mass matrix [kg m^2]
  Eigen::Matrix2d K0;  ///< (A 22)-(A 23) gravity stiffness, multiplies g [kg m]
  Eigen::Matrix2d K2;  ///< (A 24)-(A 25) speed stiffness, multiplies v^2 [kg]
  Eigen::Matrix2d C1;  ///< (A 26)-(A 27) "damping", multiplies v [kg m]
};

/// Appendix A evaluated for `p` (p.g is not used: g enters (5.3) as a factor of K0).
/// The parameters are expected validated (whipple::validate); the two cases Appendix A
/// divides by zero for are handled explicitly, see appendix_a.cpp.
/// @throws ParameterError (zero_radius_spin) for a wheel with r = 0 but Iyy != 0.
AppendixA appendix_a(const BicycleParameters& p);

}  // namespace whipple
