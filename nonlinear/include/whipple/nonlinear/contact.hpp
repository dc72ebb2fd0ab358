// Rolling contact of the knife-edge wheels on flat level ground (section 3(a)-(b)).
// The contact point of a wheel with centre c, radius r and axle n is the rim point lowest in
// the ground normal z = N z (down): c + r d, d = normalize(z - (z.n) n).
// Rear: d = z_L, so the contact is P itself and lies on the ground by the choice of
// coordinates. Front: the holonomic constraint Phi(q) = z-component of its contact = 0.
// Nonholonomic: the horizontal velocity of each wheel's material point at its contact is 0.
// G (5 x 8) rows: 0 = Phi_q (= the z-row of the front material contact point's velocity
// Jacobian: the rim tangent at the lowest point is horizontal, so moving the contact along
// the rim does not change its height), 1-2 rear contact x, y, 3-4 front contact x, y.
// G and its bias are defined in contact.cpp, compiled there for the scalars of scalar.hpp.
#pragma once

#include <Eigen/Core>

#include "whipple/nonlinear/kinematics.hpp"
#include "whipple/nonlinear/scalar.hpp"

namespace whipple {

/// Number of constraint rows in G: 1 holonomic (front height) + 4 nonholonomic.
inline constexpr int kConstraintCount = 5;

template <class T>
using ConstraintVector = Eigen::Matrix<T, kConstraintCount, 1>;
template <class T>
using ConstraintJacobian = Eigen::Matrix<T, kConstraintCount, kCoordinateCount>;

/// Direction from the front hub to its contact point.
template <class T>
struct FrontContactDirection {
  Vector3<T> d;  ///< unit vector, hub -> lowest rim point
  T p_norm;      ///< |z - (z.n) n| = cos of the wheel plane's tilt from the vertical
};

/// d = normalize(z - (z.n) n) for the front axle n (z = N z). Needs a non-vertical axle.
template <class T>
FrontContactDirection<T> front_contact_direction(const Vector3<T>& n) {
  Vector3<T> p = -n[2] * n;
  p[2] += T(1.0);
  const T p_norm = p.norm();
  return {p / p_norm, p_norm};
}

/// Front geometric contact point at a pose.
template <class T>
Vector3<T> front_contact_point(const WhippleModel& model, const TreePose<T>& pose, const FrontContactDirection<T>& d) {
  return pose.p_Fo + T(model.geometry().rF) * d.d;
}

/// G(q) from the wheels' angular Jacobians: rows of the contact material points' velocity
/// Jacobians.
template <class T>
ConstraintJacobian<T> constraint_jacobian(const TreePose<T>& pose, const AngularJacobians<T>& Jw,
                                          const Vector3<T>& p_CF);

/// The constraint bias G_dot u: the contact material points' accelerations at u' = 0,
///   a_c + alpha x (r d) + omega x (r d_dot),
/// with d_dot the rate of the geometric contact direction: rear omega_L x z_L; front from
/// n_dot = omega_H x n, p = z - (z.n) n, p_dot = -(z.n_dot) n - (z.n) n_dot,
/// d_dot = (p_dot - d (d.p_dot)) / |p|. Rows ordered like G.
template <class T>
ConstraintVector<T> constraint_bias(const WhippleModel& model, const TreePose<T>& pose, const TreeMotion<T>& motion,
                                    const FrontContactDirection<T>& front);

#define WHIPPLE_CONTACT_INSTANTIATIONS(prefix, T)                                                                    \
  prefix template ConstraintJacobian<T> constraint_jacobian(const TreePose<T>&, const AngularJacobians<T>&,          \
                                                            const Vector3<T>&);                                      \
  prefix template ConstraintVector<T> constraint_bias(const WhippleModel&, const TreePose<T>&, const TreeMotion<T>&, \
                                                      const FrontContactDirection<T>&);
WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_CONTACT_INSTANTIATIONS, extern)

}  // namespace whipple
