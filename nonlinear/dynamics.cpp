#include "whipple/nonlinear/dynamics.hpp"

#include <cmath>

#include <Eigen/Geometry>  // cross products

namespace whipple {

template <class T>
TreeState<T> tree_configuration(const WhippleModel& model, const Vector8<T>& q) {
  TreeState<T> s;
  s.pose = tree_pose(model, q);
  s.Jw = angular_jacobians(s.pose);
  s.front = front_contact_direction(s.pose.n_F);
  s.p_CF = front_contact_point(model, s.pose, s.front);
  s.Jv_R = point_jacobian(s.Jw.R, s.pose, s.pose.p_Ro);
  s.Jv_B = point_jacobian(s.Jw.B, s.pose, s.pose.p_Bo);
  s.Jv_H = point_jacobian(s.Jw.H, s.pose, s.pose.p_Ho);
  s.Jv_F = point_jacobian(s.Jw.F, s.pose, s.pose.p_Fo);
  return s;
}

template <class T>
DynamicsTerms<T> dynamics_terms(const WhippleModel& model, const TreeState<T>& s,
                                const GeneralizedInputs<T>& tau) {
  const double g = model.geometry().g;
  DynamicsTerms<T> d;
  d.M.setZero();
  d.f.setZero();
  for (const detail::BodyView<T>& b : detail::body_views(model, s)) {
    const T m(b.inertia.m);
    const Matrix3<T> I_N = detail::inertia_in_N(b);
    const Eigen::Matrix<T, 3, kCoordinateCount> IJw = I_N * b.Jw;
    d.M.noalias() += m * (b.Jv.transpose() * b.Jv);
    d.M.noalias() += b.Jw.transpose() * IJw;
    Vector3<T> force = -m * b.a_bias;  // gravity m g z, minus the bias inertia force
    force[2] += m * T(g);
    const Vector3<T> torque = -(I_N * b.alpha_bias + b.omega.cross(I_N * b.omega));
    d.f.noalias() += b.Jv.transpose() * force;
    d.f.noalias() += b.Jw.transpose() * torque;
  }
  d.f[kPhi] += tau.T_phi;
  d.f[kDelta] += tau.T_delta;
  d.f[kThetaR] += tau.T_thetaR;
  d.G = constraint_jacobian(s.pose, s.Jw, s.p_CF);
  d.Phi = s.p_CF[2];
  return d;
}

template <class T>
Energy<T> energy(const WhippleModel& model, const TreeState<T>& s, const Vector8<T>& u) {
  const ModelGeometry& g = model.geometry();
  T twice_kinetic(0.0);
  for (const detail::BodyView<T>& b : detail::body_views(model, s)) {
    const Vector3<T> v = b.Jv * u;
    twice_kinetic += T(b.inertia.m) * v.squaredNorm() +
                     b.omega.dot(detail::inertia_in_N(b) * b.omega);
  }
  const T potential = -T(g.g) * (T(g.R.m) * s.pose.p_Ro[2] + T(g.B.m) * s.pose.p_Bo[2] +
                                 T(g.H.m) * s.pose.p_Ho[2] + T(g.F.m) * s.pose.p_Fo[2]);
  return {T(0.5) * twice_kinetic, potential};
}

namespace {

template <class T>
WheelContactForce<T> in_heading_frame(const Vector3<T>& axle, const Vector3<T>& F) {
  using std::sqrt;
  // axle x N z = (n_y, -n_x, 0): horizontal and in the wheel plane.
  const T h = sqrt(axle[0] * axle[0] + axle[1] * axle[1]);
  const T tx = axle[1] / h, ty = -axle[0] / h;
  return {tx * F[0] + ty * F[1], -ty * F[0] + tx * F[1], -F[2]};
}

}  // namespace

template <class T>
ContactForces<T> contact_forces(const WhippleModel& model, const TreeState<T>& s,
                                const Vector8<T>& u_dot, const ConstraintVector<T>& lambda) {
  const ModelGeometry& g = model.geometry();
  const Vector3<T> F_front(lambda[3], lambda[4], lambda[0]);
  Vector3<T> momentum_rate = Vector3<T>::Zero();
  for (const detail::BodyView<T>& b : detail::body_views(model, s)) {
    momentum_rate += T(b.inertia.m) * (b.Jv * u_dot + b.a_bias);
  }
  Vector3<T> F_rear(lambda[1], lambda[2], momentum_rate[2] - T(g.mT * g.g) - F_front[2]);
  return {in_heading_frame(s.pose.y_L, F_rear), in_heading_frame(s.pose.n_F, F_front)};
}

WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_DYNAMICS_INSTANTIATIONS, )

}  // namespace whipple
