// Rolling contact of the knife-edge wheels on flat level ground (section 3(a)-(b)).
// The contact point of a wheel with centre c, radius r and axle n is the rim point lowest in
// the ground normal z = N z (down): c + r d, d = normalize(z - (z.n) n).
// Rear: d = z_L, so the contact is P itself and lies on the ground by the choice of
// coordinates. Front: the holonomic constraint Phi(q) = z-component of its contact = 0.
// Nonholonomic: the horizontal velocity of each wheel's material point at its contact is 0.
// G (5 x 8) rows: 0 = Phi_q (= the z-row of the front material contact point's velocity
// Jacobian: the rim tangent at the lowest point is horizontal, so moving the contact along
// the rim does not change its height), 1-2 rear contact x, y, 3-4 front contact x, y.
#pragma once

#include <Eigen/Core>

#include "whipple/nonlinear/kinematics.hpp"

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
Vector3<T> front_contact_point(const WhippleModel& model, const TreePose<T>& pose,
                               const FrontContactDirection<T>& d) {
  return pose.p_Fo + T(model.geometry().rF) * d.d;
}

/// G(q) from the wheels' angular Jacobians: rows of the contact material points' velocity
/// Jacobians.
template <class T>
ConstraintJacobian<T> constraint_jacobian(const TreePose<T>& pose,
                                          const AngularJacobians<T>& Jw,
                                          const Vector3<T>& p_CF) {
  ConstraintJacobian<T> G;
  const Jacobian3x8<T> J_rear = point_jacobian(Jw.R, pose, pose.p_P);
  const Jacobian3x8<T> J_front = point_jacobian(Jw.F, pose, p_CF);
  G.row(0) = J_front.row(2);
  G.template middleRows<2>(1) = J_rear.template topRows<2>();
  G.template middleRows<2>(3) = J_front.template topRows<2>();
  return G;
}

/// The constraint bias G_dot u: the contact material points' accelerations at u' = 0,
///   a_c + alpha x (r d) + omega x (r d_dot),
/// with d_dot the rate of the geometric contact direction: rear omega_L x z_L; front from
/// n_dot = omega_H x n, p = z - (z.n) n, p_dot = -(z.n_dot) n - (z.n) n_dot,
/// d_dot = (p_dot - d (d.p_dot)) / |p|. Rows ordered like G.
template <class T>
ConstraintVector<T> constraint_bias(const WhippleModel& model, const TreePose<T>& pose,
                                    const TreeMotion<T>& motion,
                                    const FrontContactDirection<T>& front) {
  const ModelGeometry& g = model.geometry();
  const Vector3<T> r_rear = T(g.rR) * pose.z_L;
  const Vector3<T> rd_dot_rear = T(g.rR) * motion.w_L.cross(pose.z_L);
  const Vector3<T> a_rear = motion.a_Ro + motion.alpha_R.cross(r_rear) + motion.w_R.cross(rd_dot_rear);

  const Vector3<T> n_dot = motion.w_H.cross(pose.n_F);
  const Vector3<T> p_dot = -n_dot[2] * pose.n_F - pose.n_F[2] * n_dot;
  const Vector3<T> d_dot = (p_dot - front.d * front.d.dot(p_dot)) / front.p_norm;
  const Vector3<T> r_front = T(g.rF) * front.d;
  const Vector3<T> a_front =
      motion.a_Fo + motion.alpha_F.cross(r_front) + motion.w_F.cross(T(g.rF) * d_dot);

  ConstraintVector<T> bias;
  bias << a_front[2], a_rear[0], a_rear[1], a_front[0], a_front[1];
  return bias;
}

}  // namespace whipple
