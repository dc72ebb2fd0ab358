// The equations of motion at one state (`whipple eom`): from the seven free
// coordinates and the three independent speeds, the pitch theta_B (holonomic constraint),
// the five dependent rates (G u = 0), and the accelerations and contact-force multipliers of
// the Newton-Euler equations with the acceleration-level constraints (dynamics.hpp),
//   [M  G^T] [ u'     ]   [ f        ]
//   [G  0  ] [-lambda ] = [ -G_dot u ].
// A clean function of (coordinates, speeds, inputs), templated on the scalar, so that its
// linearization can differentiate it with ceres::Jet (pitch.hpp and eom_linear_solve.hpp keep
// the derivatives exact). No integration: exact to round-off.
#pragma once

#include <string>

#include <Eigen/Core>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/contact.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/eom_linear_solve.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"
#include "whipple/nonlinear/scalar.hpp"

namespace whipple {

/// Index of each free coordinate in EomCoordinates (all of q but theta_B).
enum EomCoordinate : int {
  kEomXP = 0, kEomYP, kEomPsi, kEomPhi, kEomDelta, kEomThetaR, kEomThetaF };
/// Index of each independent speed in EomSpeeds.
enum EomSpeed : int { kEomPhiDot = 0, kEomDeltaDot, kEomThetaRDot };

/// (x_P, y_P, psi, phi, delta, theta_R, theta_F) [m, m, rad, rad, rad, rad, rad].
template <class T>
using EomCoordinates = Eigen::Matrix<T, 7, 1>;
/// (dphi/dt, ddelta/dt, dtheta_R/dt) [rad/s]; forward motion has dtheta_R/dt = -v / rR.
template <class T>
using EomSpeeds = Eigen::Matrix<T, 3, 1>;

/// The state and its time derivatives.
template <class T>
struct EquationsOfMotion {
  T theta_B;                      ///< rear frame pitch from Phi = 0 [rad]
  Vector8<T> q;                   ///< all eight coordinates
  Vector8<T> u;                   ///< all eight rates (dependent ones from G u = 0)
  Vector8<T> u_dot;               ///< all eight accelerations
  ConstraintVector<T> lambda;     ///< contact-force multipliers, order of G's rows [N]
  ContactForces<T> contact_forces;  ///< in each wheel's heading frame [N]
};

/// The equations of motion at (coordinates, speeds) with inputs tau.
/// @throws NoConfigurationError if no pitch puts the front wheel on the ground (pitch.hpp),
///   or if the three speeds do not determine the others at this configuration.
template <class T>
EquationsOfMotion<T> equations_of_motion(const WhippleModel& model,
                                         const EomCoordinates<T>& coordinates,
                                         const EomSpeeds<T>& speeds,
                                         const GeneralizedInputs<T>& tau = {}) {
  constexpr int kFree[7] = {kXP, kYP, kPsi, kPhi, kDelta, kThetaR, kThetaF};
  constexpr int kIndependent[3] = {kPhi, kDelta, kThetaR};
  constexpr int kDependent[5] = {kXP, kYP, kPsi, kThetaB, kThetaF};
  EquationsOfMotion<T> eom;
  eom.theta_B = solve_pitch(model, coordinates[kEomPhi], coordinates[kEomDelta]);
  for (int i = 0; i < 7; ++i) eom.q[kFree[i]] = coordinates[i];
  eom.q[kThetaB] = eom.theta_B;

  // Dependent rates: G_dependent u_dependent = -G_independent u_independent.
  eom.u.setZero();
  for (int i = 0; i < 3; ++i) eom.u[kIndependent[i]] = speeds[i];
  const TreePose<T> pose = tree_pose(model, eom.q);
  const ConstraintJacobian<T> G = constraint_jacobian(
      pose, angular_jacobians(pose),
      front_contact_point(model, pose, front_contact_direction(pose.n_F)));
  Eigen::Matrix<T, 5, 5> G_dependent;
  for (int j = 0; j < 5; ++j) G_dependent.col(j) = G.col(kDependent[j]);
  const auto u_dependent = detail::solve_dense<5>(G_dependent, ConstraintVector<T>(-(G * eom.u)));
  if (!u_dependent) {
    throw NoConfigurationError(
        concat({"steer delta = ", format_exact(value_of(coordinates[kEomDelta])),
                " rad: the speeds phi_dot, delta_dot, theta_R_dot do not determine the motion "
                "here (the front wheel is crosswise to the line between the contacts)"}));
  }
  for (int j = 0; j < 5; ++j) eom.u[kDependent[j]] = (*u_dependent)[j];

  // Accelerations and multipliers from the Newton-Euler equations and G u' = -G_dot u. The
  // matrix is regular where G has full row rank (checked above) and M is positive definite
  // on the constraints' null space, i.e. every allowed motion has kinetic energy.
  const TreeState<T> state = tree_state(model, eom.q, eom.u);
  const auto solved = constrained_accelerations(model, state, dynamics_terms(model, state, tau));
  if (!solved) {
    throw NonlinearModelError(
        "the nonlinear model needs every motion that the constraints allow to carry kinetic "
        "energy: the mass matrix is singular on them for this bicycle");
  }
  eom.u_dot = solved->u_dot;
  eom.lambda = solved->lambda;
  eom.contact_forces = contact_forces(model, state, eom.u_dot, eom.lambda);
  return eom;
}

}  // namespace whipple
