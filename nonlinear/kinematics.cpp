#include "whipple/nonlinear/kinematics.hpp"

#include <cmath>

#include <Eigen/Geometry>  // cross products

namespace whipple {

template <class T>
LeanSteerRotations<T> lean_steer_rotations(const WhippleModel& model, const T& phi, const T& delta) {
  using std::cos;
  using std::sin;
  const ModelGeometry& g = model.geometry();
  return {rotation_x<T>(cos(phi), sin(phi)), rotation_about_axis<T>(cos(delta), sin(delta), g.e_eT_B, g.e_cross_B)};
}

template <class T>
void tree_pose(const WhippleModel& model, const Vector8<T>& q, const LeanSteerRotations<T>& joints, TreePose<T>& pose) {
  using std::cos;
  using std::sin;
  const ModelGeometry& g = model.geometry();
  const T c_psi = cos(q[kPsi]), s_psi = sin(q[kPsi]);
  const Matrix3<T> R_NL = rotation_z_times(c_psi, s_psi, joints.R_YL);
  pose.R_NB = times_rotation_y(R_NL, T(cos(q[kThetaB])), T(sin(q[kThetaB])));
  pose.R_NH = pose.R_NB * joints.R_BH;
  pose.x_Y << c_psi, s_psi, T(0.0);  // R_NY's first column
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
}

template <class T>
void angular_jacobians(const TreePose<T>& pose, AngularJacobians<T>& J) {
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
}

template <class T>
Jacobian3x8<T> point_jacobian(const Jacobian3x8<T>& Jw, const TreePose<T>& pose, const Vector3<T>& p) {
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

  // Points: P has no bias acceleration (its velocity (x_P', y_P', 0) is u's); Ro is fixed in L.
  const Vector3<T> r_PRo = pose.p_Ro - pose.p_P;
  m.a_Ro = alpha_L.cross(r_PRo) + m.w_L.cross(m.w_L.cross(r_PRo));
  const auto point_bias = [](const Vector3<T>& a_o, const Vector3<T>& alpha, const Vector3<T>& w,
                             const Vector3<T>& r) -> Vector3<T> { return a_o + alpha.cross(r) + w.cross(w.cross(r)); };
  m.a_Bo = point_bias(m.a_Ro, m.alpha_B, m.w_B, pose.p_Bo - pose.p_Ro);
  const Vector3<T> r_RoS = pose.p_S - pose.p_Ro;
  m.a_S = point_bias(m.a_Ro, m.alpha_B, m.w_B, r_RoS);
  m.a_Ho = point_bias(m.a_S, m.alpha_H, m.w_H, pose.p_Ho - pose.p_S);
  m.a_Fo = point_bias(m.a_S, m.alpha_H, m.w_H, pose.p_Fo - pose.p_S);
  return m;
}

template <class T>
BodyVelocities<T> body_velocities(const TreePose<T>& pose, const Vector8<T>& r) {
  // The columns of angular_jacobians and point_jacobian, summed along the tree: yaw and lean
  // turn L about P, pitch turns B about Ro, steer turns H about S, the spins move no hub.
  const Vector3<T> w_L = Vector3<T>(T(0.0), T(0.0), r[kPsi]) + pose.x_Y * r[kPhi];
  const Vector3<T> w_B = w_L + pose.y_L * r[kThetaB];
  const Vector3<T> w_H = w_B + pose.e_N * r[kDelta];
  const Vector3<T> v_Ro = Vector3<T>(r[kXP], r[kYP], T(0.0)) + w_L.cross(pose.p_Ro - pose.p_P);
  const Vector3<T> v_S = v_Ro + w_B.cross(pose.p_S - pose.p_Ro);
  BodyVelocities<T> b;
  b.omega = {w_B + pose.y_L * r[kThetaR], w_B, w_H, w_H + pose.n_F * r[kThetaF]};
  b.v = {v_Ro, v_Ro + w_B.cross(pose.p_Bo - pose.p_Ro), v_S + w_H.cross(pose.p_Ho - pose.p_S),
         v_S + w_H.cross(pose.p_Fo - pose.p_S)};
  return b;
}

template <class T>
Vector8<T> generalized_forces(const TreePose<T>& pose, const BodyWrenches<T>& w) {
  const std::array<Vector3<T>, 4>& F = w.force;  // R, B, H, F
  const std::array<Vector3<T>, 4>& M = w.torque;
  // The joints of body_velocities from the tip inward: steer about S moves H and F, pitch
  // about Ro moves all four bodies (R's mass centre is Ro), yaw and lean about P all four.
  const Vector3<T> F_front = F[2] + F[3];
  const Vector3<T> M_S = (pose.p_Ho - pose.p_S).cross(F[2]) + (pose.p_Fo - pose.p_S).cross(F[3]) + M[2] + M[3];
  const Vector3<T> F_all = F[0] + F[1] + F_front;
  const Vector3<T> M_Ro =
      M_S + (pose.p_S - pose.p_Ro).cross(F_front) + (pose.p_Bo - pose.p_Ro).cross(F[1]) + M[0] + M[1];
  const Vector3<T> M_P = M_Ro + (pose.p_Ro - pose.p_P).cross(F_all);
  Vector8<T> Q;
  Q[kXP] = F_all[0];
  Q[kYP] = F_all[1];
  Q[kPsi] = M_P[2];  // yaw about N z
  Q[kPhi] = pose.x_Y.dot(M_P);
  Q[kThetaB] = pose.y_L.dot(M_Ro);
  Q[kThetaR] = pose.y_L.dot(M[0]);  // the spins turn their wheel alone and move no hub
  Q[kDelta] = pose.e_N.dot(M_S);
  Q[kThetaF] = pose.n_F.dot(M[3]);
  return Q;
}

WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_KINEMATICS_INSTANTIATIONS, )

}  // namespace whipple
