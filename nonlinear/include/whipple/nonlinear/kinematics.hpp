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
// Written once for any scalar T (double, ceres::Jet).
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/rotation.hpp"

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

/// The tree's poses at q (section 3(b)).
template <class T>
TreePose<T> tree_pose(const WhippleModel& model, const Vector8<T>& q) {
  using std::cos;
  using std::sin;
  const ModelGeometry& g = model.geometry();
  TreePose<T> pose;
  const Matrix3<T> R_NY = rotation_z<T>(cos(q[kPsi]), sin(q[kPsi]));
  const Matrix3<T> R_NL = R_NY * rotation_x<T>(cos(q[kPhi]), sin(q[kPhi]));
  pose.R_NB = R_NL * rotation_y<T>(cos(q[kThetaB]), sin(q[kThetaB]));
  pose.R_NH = pose.R_NB * rotation_about_axis<T>(cos(q[kDelta]), sin(q[kDelta]), g.e_eT_B,
                                                 g.e_cross_B);
  pose.x_Y = R_NY.col(0);
  pose.y_L = R_NL.col(1);
  pose.z_L = R_NL.col(2);
  pose.e_N = pose.R_NB * g.e_B.template cast<T>();
  pose.n_F = pose.R_NH.col(1);
  pose.p_P << q[kXP], q[kYP], T(0.0);
  pose.p_Ro = pose.p_P - T(g.rR) * pose.z_L;
  pose.p_Bo = pose.p_Ro + pose.R_NB * g.p_RoBo_B.template cast<T>();
  pose.p_S = pose.p_Ro + pose.R_NB * g.p_RoS_B.template cast<T>();
  pose.p_Ho = pose.p_S + pose.R_NH * g.p_SHo_H.template cast<T>();
  pose.p_Fo = pose.p_S + pose.R_NH * g.p_SFo_H.template cast<T>();
  return pose;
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
AngularJacobians<T> angular_jacobians(const TreePose<T>& pose) {
  AngularJacobians<T> J;
  J.B.setZero();
  J.B.col(kPsi) << T(0.0), T(0.0), T(1.0);
  J.B.col(kPhi) = pose.x_Y;
  J.B.col(kThetaB) = pose.y_L;
  J.R = J.B;
  J.R.col(kThetaR) = pose.y_L;
  J.H = J.B;
  J.H.col(kDelta) = pose.e_N;
  J.F = J.H;
  J.F.col(kThetaF) = pose.n_F;
  return J;
}

/// Velocity Jacobian of the material point at p of a body with angular Jacobian Jw: the
/// translations x_P, y_P move it along N x, N y; each rotation k moves it by
/// axis_k x (p - o_k), o_k a point on joint k's axis (P for yaw and lean, Ro for pitch and
/// rear spin, S for steer, Fo for front spin).
template <class T>
Jacobian3x8<T> point_jacobian(const Jacobian3x8<T>& Jw, const TreePose<T>& pose,
                              const Vector3<T>& p) {
  Jacobian3x8<T> Jv;
  Jv.col(kXP) << T(1.0), T(0.0), T(0.0);
  Jv.col(kYP) << T(0.0), T(1.0), T(0.0);
  const Vector3<T> r_P = p - pose.p_P;
  const Vector3<T> r_Ro = p - pose.p_Ro;
  Jv.col(kPsi) = Jw.col(kPsi).cross(r_P);
  Jv.col(kPhi) = Jw.col(kPhi).cross(r_P);
  Jv.col(kThetaB) = Jw.col(kThetaB).cross(r_Ro);
  Jv.col(kDelta) = Jw.col(kDelta).cross(p - pose.p_S);
  Jv.col(kThetaR) = Jw.col(kThetaR).cross(r_Ro);
  Jv.col(kThetaF) = Jw.col(kThetaF).cross(p - pose.p_Fo);
  return Jv;
}

/// Angular velocities and bias accelerations (J_dot u: the accelerations at u' = 0) of the
/// tree's frames and points, by the recursive formulas in the header comment.
template <class T>
struct TreeMotion {
  Vector3<T> w_L, w_B, w_R, w_H, w_F;  ///< angular velocities of L, B, R, H, F
  Vector3<T> alpha_B, alpha_R, alpha_H, alpha_F;  ///< bias angular accelerations
  Vector3<T> v_Ro, v_Fo;               ///< hub velocities
  Vector3<T> a_Ro, a_Bo, a_S, a_Ho, a_Fo;  ///< bias accelerations of the points of TreePose
};

template <class T>
TreeMotion<T> tree_motion(const TreePose<T>& pose, const Vector8<T>& u) {
  TreeMotion<T> m;
  const Vector3<T> w_Y(T(0.0), T(0.0), u[kPsi]);
  const Vector3<T> lean = pose.x_Y * u[kPhi];
  const Vector3<T> pitch = pose.y_L * u[kThetaB];
  const Vector3<T> steer = pose.e_N * u[kDelta];
  const Vector3<T> spin_R = pose.y_L * u[kThetaR];
  const Vector3<T> spin_F = pose.n_F * u[kThetaF];
  m.w_L = w_Y + lean;
  const Vector3<T> alpha_L = w_Y.cross(lean);
  m.w_B = m.w_L + pitch;
  m.alpha_B = alpha_L + m.w_L.cross(pitch);
  m.w_R = m.w_B + spin_R;
  m.alpha_R = m.alpha_B + m.w_B.cross(spin_R);
  m.w_H = m.w_B + steer;
  m.alpha_H = m.alpha_B + m.w_B.cross(steer);
  m.w_F = m.w_H + spin_F;
  m.alpha_F = m.alpha_H + m.w_H.cross(spin_F);

  // Points: P moves with (x_P', y_P', 0) and has no bias acceleration; Ro is fixed in L.
  const Vector3<T> v_P(u[kXP], u[kYP], T(0.0));
  const Vector3<T> r_PRo = pose.p_Ro - pose.p_P;
  m.v_Ro = v_P + m.w_L.cross(r_PRo);
  m.a_Ro = alpha_L.cross(r_PRo) + m.w_L.cross(m.w_L.cross(r_PRo));
  const auto point_bias = [](const Vector3<T>& a_o, const Vector3<T>& alpha,
                             const Vector3<T>& w, const Vector3<T>& r) -> Vector3<T> {
    return a_o + alpha.cross(r) + w.cross(w.cross(r));
  };
  m.a_Bo = point_bias(m.a_Ro, m.alpha_B, m.w_B, pose.p_Bo - pose.p_Ro);
  const Vector3<T> r_RoS = pose.p_S - pose.p_Ro;
  m.a_S = point_bias(m.a_Ro, m.alpha_B, m.w_B, r_RoS);
  const Vector3<T> v_S = m.v_Ro + m.w_B.cross(r_RoS);
  m.a_Ho = point_bias(m.a_S, m.alpha_H, m.w_H, pose.p_Ho - pose.p_S);
  const Vector3<T> r_SFo = pose.p_Fo - pose.p_S;
  m.a_Fo = point_bias(m.a_S, m.alpha_H, m.w_H, r_SFo);
  m.v_Fo = v_S + m.w_H.cross(r_SFo);
  return m;
}

}  // namespace whipple
