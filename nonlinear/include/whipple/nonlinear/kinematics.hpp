// Tree kinematics of the Whipple bicycle (section 3(b), Figure 2): the open chain
//   N -> (x_P, y_P) -> yaw psi -> lean phi (frame L, origin at the rear contact P)
//     -> rear hub Ro = P - rR z_L -> pitch theta_B about L's y axis (frame B)
//     -> rear wheel R (theta_R about B's y axis)
//     -> steer delta about the steer axis through S (frame H) -> front wheel F (theta_F)
// before any contact constraint: body poses, the velocity Jacobians of the mass centres and
// angular velocities (columns = the motion of one coordinate), and the bias accelerations
// (the accelerations at u' = 0, i.e. J_dot u) by the recursive formulas
//   omega_child = omega_parent + axis qdot,  alpha_child = alpha_parent + omega_parent x axis qdot,
//   a_point = a_origin + alpha x r + omega x (omega x r).
// Written once for any scalar T (double, ceres::Jet) in kinematics.cpp, compiled there for
// the scalars of scalar.hpp.
#pragma once

#include <array>

#include <Eigen/Core>

#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/rotation.hpp"
#include "whipple/nonlinear/scalar.hpp"

namespace whipple {

template <class T>
using Jacobian3x8 = Eigen::Matrix<T, 3, kCoordinateCount>;

/// Orientations and points of the tree at q (all vectors in N components).
template <class T>
struct TreePose {
  Matrix3<T> R_NB;  ///< rear frame B (and rear wheel axes up to the spin theta_R)
  Matrix3<T> R_NH;  ///< front frame H (and front wheel axes up to the spin theta_F)
  Vector3<T> x_Y;   ///< yawed x axis: the lean axis
  Vector3<T> y_L;   ///< lean frame y axis = B's y axis: pitch axis and rear axle
  Vector3<T> z_L;   ///< lean frame z axis: from the rear hub to the rear contact, unit
  Vector3<T> e_N;   ///< steer axis (down)
  Vector3<T> n_F;   ///< front axle (H's y axis)
  Vector3<T> p_P;   ///< rear contact P (on the ground by construction)
  Vector3<T> p_Ro;  ///< rear hub = rear wheel mass centre
  Vector3<T> p_Bo;  ///< rear frame mass centre
  Vector3<T> p_S;   ///< steer axis point S (ground point of the reference configuration)
  Vector3<T> p_Ho;  ///< front frame mass centre
  Vector3<T> p_Fo;  ///< front hub = front wheel mass centre
};

/// The lean and steer joints' rotations, rotation_x by phi (L in the yawed frame) and R_BH
/// about the steer axis by delta: the pitch solve needs them at every Newton step, and the
/// pose of the pitch it finds takes them from there.
template <class T>
struct LeanSteerRotations {
  Matrix3<T> R_YL;
  Matrix3<T> R_BH;
};

template <class T>
LeanSteerRotations<T> lean_steer_rotations(const WhippleModel& model, const T& phi, const T& delta);

/// The tree's poses at q (section 3(b)), with the rotations of q's lean and steer, into `pose`
/// in place (a tree state built where it is kept: tree_geometry in dynamics.hpp).
template <class T>
void tree_pose(const WhippleModel& model, const Vector8<T>& q, const LeanSteerRotations<T>& joints, TreePose<T>& pose);

/// The same as new poses.
template <class T>
TreePose<T> tree_pose(const WhippleModel& model, const Vector8<T>& q, const LeanSteerRotations<T>& joints) {
  TreePose<T> pose;
  tree_pose(model, q, joints, pose);
  return pose;
}

/// The tree's poses at q.
template <class T>
TreePose<T> tree_pose(const WhippleModel& model, const Vector8<T>& q) {
  return tree_pose(model, q, lean_steer_rotations(model, q[kPhi], q[kDelta]));
}

/// Angular velocity Jacobians of the four bodies (omega_i = Jw_i u): column k is the unit
/// rotation of joint k if body i lies beyond it, else zero.
template <class T>
struct AngularJacobians {
  Jacobian3x8<T> B;  ///< rear frame: psi (N z), phi (x_Y), theta_B (y_L)
  Jacobian3x8<T> R;  ///< rear wheel: B's and theta_R (y_L)
  Jacobian3x8<T> H;  ///< front frame: B's and delta (e_N)
  Jacobian3x8<T> F;  ///< front wheel: H's and theta_F (n_F)
};

template <class T>
void angular_jacobians(const TreePose<T>& pose, AngularJacobians<T>& J);

/// The same as new Jacobians.
template <class T>
AngularJacobians<T> angular_jacobians(const TreePose<T>& pose) {
  AngularJacobians<T> J;
  angular_jacobians(pose, J);
  return J;
}

/// Velocity Jacobian of the material point at p of a body with angular Jacobian Jw: the
/// translations x_P, y_P move it along N x, N y; each rotation k moves it by
/// axis_k x (p - o_k), o_k a point on joint k's axis (P for yaw and lean, Ro for pitch and
/// rear spin, S for steer, Fo for front spin).
template <class T>
Jacobian3x8<T> point_jacobian(const Jacobian3x8<T>& Jw, const TreePose<T>& pose, const Vector3<T>& p);

/// Angular velocities and bias accelerations (J_dot u: the accelerations at u' = 0) of the
/// tree's frames and points, by the recursive formulas in the header comment.
template <class T>
struct TreeMotion {
  Vector3<T> w_L, w_B, w_R, w_H, w_F;             ///< angular velocities of L, B, R, H, F
  Vector3<T> alpha_B, alpha_R, alpha_H, alpha_F;  ///< bias angular accelerations
  Vector3<T> a_Ro, a_Bo, a_S, a_Ho, a_Fo;         ///< bias accelerations of the points of TreePose
};

template <class T>
TreeMotion<T> tree_motion(const TreePose<T>& pose, const Vector8<T>& u);

/// The four bodies' angular and mass-centre velocities at rates r, in the order R, B, H, F:
/// Jw r and Jv r of the tree, by its recursion (each body's from its parent's) rather than
/// the 3 x 8 products.
template <class T>
struct BodyVelocities {
  std::array<Vector3<T>, 4> omega;  ///< angular velocities
  std::array<Vector3<T>, 4> v;      ///< mass-centre velocities
};

template <class T>
BodyVelocities<T> body_velocities(const TreePose<T>& pose, const Vector8<T>& r);

/// Forces (at the mass centres) and torques on the four bodies, in the order R, B, H, F.
template <class T>
struct BodyWrenches {
  std::array<Vector3<T>, 4> force;
  std::array<Vector3<T>, 4> torque;
};

/// The generalized forces of body wrenches, Q = sum_i Jv_i^T F_i + Jw_i^T T_i: the transpose
/// of body_velocities (the power sum_i v_i . F_i + omega_i . T_i is r . Q), by the tree's
/// backward recursion: each joint's axis against the moment, about a point of that axis, of
/// the wrenches of the bodies beyond it; the translations against their sum.
template <class T>
Vector8<T> generalized_forces(const TreePose<T>& pose, const BodyWrenches<T>& w);

#define WHIPPLE_KINEMATICS_INSTANTIATIONS(prefix, T)                                                                  \
  prefix template LeanSteerRotations<T> lean_steer_rotations(const WhippleModel&, const T&, const T&);                \
  prefix template void tree_pose(const WhippleModel&, const Vector8<T>&, const LeanSteerRotations<T>&, TreePose<T>&); \
  prefix template void angular_jacobians(const TreePose<T>&, AngularJacobians<T>&);                                   \
  prefix template Jacobian3x8<T> point_jacobian(const Jacobian3x8<T>&, const TreePose<T>&, const Vector3<T>&);        \
  prefix template TreeMotion<T> tree_motion(const TreePose<T>&, const Vector8<T>&);                                   \
  prefix template BodyVelocities<T> body_velocities(const TreePose<T>&, const Vector8<T>&);                           \
  prefix template Vector8<T> generalized_forces(const TreePose<T>&, const BodyWrenches<T>&);
WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_KINEMATICS_INSTANTIATIONS, extern)

}  // namespace whipple
