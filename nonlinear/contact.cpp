#include "whipple/nonlinear/contact.hpp"

#include <Eigen/Geometry>  // cross products

namespace whipple {

template <class T>
ConstraintJacobian<T> constraint_jacobian(const TreePose<T>& pose, const AngularJacobians<T>& Jw,
                                          const Vector3<T>& p_CF) {
  ConstraintJacobian<T> G = ConstraintJacobian<T>::Zero();
  // Rear: the velocity of the rear wheel's material point at P (point_jacobian's columns
  // written out, section 4): the translations move it along N x and N y; yaw and lean turn
  // about axes through P and move it not; pitch and the rear spin both turn it about the
  // rear axle y_L through Ro; the steer and the front spin turn no part of the rear wheel.
  const Vector3<T> about_rear_axle = Jw.R.col(kThetaR).cross(pose.p_P - pose.p_Ro);
  G(1, kXP) = T(1.0);
  G(2, kYP) = T(1.0);
  G.template block<2, 1>(1, kThetaB) = about_rear_axle.template head<2>();  // Jw.R's theta_B column is y_L too
  G.template block<2, 1>(1, kThetaR) = about_rear_axle.template head<2>();
  // Front: the velocity of the front wheel's material point at its contact, rows z (Phi_q), x
  // and y, of point_jacobian's columns but the rear spin's, which turns no part of the front
  // wheel: the translations, yaw and lean about P, pitch about Ro, steer about S, the front
  // spin about Fo.
  const auto front = [&G](int c, const Vector3<T>& v) {
    G(0, c) = v[2];
    G(3, c) = v[0];
    G(4, c) = v[1];
  };
  G(3, kXP) = T(1.0);
  G(4, kYP) = T(1.0);
  const Vector3<T> r_P = p_CF - pose.p_P;
  front(kPsi, Jw.F.col(kPsi).cross(r_P));
  front(kPhi, Jw.F.col(kPhi).cross(r_P));
  front(kThetaB, Jw.F.col(kThetaB).cross(p_CF - pose.p_Ro));
  front(kDelta, Jw.F.col(kDelta).cross(p_CF - pose.p_S));
  front(kThetaF, Jw.F.col(kThetaF).cross(p_CF - pose.p_Fo));
  return G;
}

template <class T>
ConstraintVector<T> constraint_bias(const WhippleModel& model, const TreePose<T>& pose, const TreeMotion<T>& motion,
                                    const FrontContactDirection<T>& front) {
  const ModelGeometry& g = model.geometry();
  const Vector3<T> r_rear = T(g.rR) * pose.z_L;
  const Vector3<T> rd_dot_rear = T(g.rR) * motion.w_L.cross(pose.z_L);
  const Vector3<T> a_rear = motion.a_Ro + motion.alpha_R.cross(r_rear) + motion.w_R.cross(rd_dot_rear);

  const Vector3<T> n_dot = motion.w_H.cross(pose.n_F);
  const Vector3<T> p_dot = -n_dot[2] * pose.n_F - pose.n_F[2] * n_dot;
  const Vector3<T> d_dot = (p_dot - front.d * front.d.dot(p_dot)) / front.p_norm;
  const Vector3<T> r_front = T(g.rF) * front.d;
  const Vector3<T> a_front = motion.a_Fo + motion.alpha_F.cross(r_front) + motion.w_F.cross(T(g.rF) * d_dot);

  ConstraintVector<T> bias;
  bias << a_front[2], a_rear[0], a_rear[1], a_front[0], a_front[1];
  return bias;
}

WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_CONTACT_INSTANTIATIONS, )

}  // namespace whipple
