// The equations of motion at one state (`whipple eom`): from the seven free
// coordinates and the three independent speeds, the pitch theta_B (holonomic constraint),
// the five dependent rates (G u = 0), and the accelerations and contact-force multipliers of
// the Newton-Euler equations with the acceleration-level constraints (dynamics.hpp),
//   [M  G^T] [ u'     ]   [ f        ]
//   [G  0  ] [-lambda ] = [ -G_dot u ].
// A clean function of (coordinates, speeds, inputs), templated on the scalar, so that its
// linearization can differentiate it with ceres::Jet (pitch.hpp and eom_linear_solve.hpp keep
// the derivatives exact). No integration: exact to round-off. Defined in eom.cpp, compiled
// there for the scalars of scalar.hpp.
#pragma once

#include <array>
#include <string_view>

#include <Eigen/Core>

#include "whipple/nonlinear/contact.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/scalar.hpp"

namespace whipple {

/// Index of each free coordinate in EomCoordinates (all of q but theta_B, the order of
/// kFreeCoordinates).
enum EomCoordinate : int { kEomXP = 0, kEomYP, kEomPsi, kEomPhi, kEomDelta, kEomThetaR, kEomThetaF };
static_assert(kFreeCoordinates[kEomXP] == kXP && kFreeCoordinates[kEomYP] == kYP && kFreeCoordinates[kEomPsi] == kPsi &&
              kFreeCoordinates[kEomPhi] == kPhi && kFreeCoordinates[kEomDelta] == kDelta &&
              kFreeCoordinates[kEomThetaR] == kThetaR && kFreeCoordinates[kEomThetaF] == kThetaF);
/// Index of each independent speed in EomSpeeds.
enum EomSpeed : int { kEomPhiDot = 0, kEomDeltaDot, kEomThetaRDot };

/// The names of EomCoordinates' entries: kCoordinateNames of kFreeCoordinates.
inline constexpr std::array<std::string_view, 7> kEomCoordinateNames = [] {
  std::array<std::string_view, 7> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = kCoordinateNames[kFreeCoordinates[i]];
  return names;
}();
/// The names of EomSpeeds' entries, as in the JSON outputs.
inline constexpr std::array<std::string_view, 3> kEomSpeedNames = {"phi_dot", "delta_dot", "theta_R_dot"};

/// (x_P, y_P, psi, phi, delta, theta_R, theta_F) [m, m, rad, rad, rad, rad, rad].
template <class T>
using EomCoordinates = Eigen::Matrix<T, 7, 1>;
/// (dphi/dt, ddelta/dt, dtheta_R/dt) [rad/s]; forward motion has dtheta_R/dt = -v / rR.
template <class T>
using EomSpeeds = Eigen::Matrix<T, 3, 1>;

/// The state and its time derivatives.
template <class T>
struct EquationsOfMotion {
  T theta_B;                        ///< rear frame pitch from Phi = 0 [rad]
  Vector8<T> q;                     ///< all eight coordinates
  Vector8<T> u;                     ///< all eight rates (dependent ones from G u = 0)
  Vector8<T> u_dot;                 ///< all eight accelerations
  ConstraintVector<T> lambda;       ///< contact-force multipliers, order of G's rows [N]
  ContactForces<T> contact_forces;  ///< in each wheel's heading frame [N]
};

/// The equations of motion at (coordinates, speeds) with inputs tau.
/// @throws NoConfigurationError if no pitch puts the front wheel on the ground (pitch.hpp),
///   or if the three speeds do not determine the others at this configuration.
template <class T>
EquationsOfMotion<T> equations_of_motion(const WhippleModel& model, const EomCoordinates<T>& coordinates,
                                         const EomSpeeds<T>& speeds, const GeneralizedInputs<T>& tau = {});

/// The same at a configuration q whose pitch theta_B already satisfies the holonomic
/// constraint (a caller that solved it once for several evaluations at one configuration).
/// @throws NoConfigurationError if the three speeds do not determine the others at q.
template <class T>
EquationsOfMotion<T> equations_of_motion_on_constraint(const WhippleModel& model, const Vector8<T>& q,
                                                       const EomSpeeds<T>& speeds,
                                                       const GeneralizedInputs<T>& tau = {});

#define WHIPPLE_EOM_INSTANTIATIONS(prefix, T)                                                                 \
  prefix template EquationsOfMotion<T> equations_of_motion(const WhippleModel&, const EomCoordinates<T>&,     \
                                                           const EomSpeeds<T>&, const GeneralizedInputs<T>&); \
  prefix template EquationsOfMotion<T> equations_of_motion_on_constraint(                                     \
      const WhippleModel&, const Vector8<T>&, const EomSpeeds<T>&, const GeneralizedInputs<T>&);
WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_EOM_INSTANTIATIONS, extern)

}  // namespace whipple
