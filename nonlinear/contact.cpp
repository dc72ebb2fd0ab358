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
  const Jacobian3x8<T> J_front = point_jacobian(Jw.F, pose, p_CF);
  G.row(0) = J_front.row(2);
  G.template middleRows<2>(3) = J_front.template topRows<2>();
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
