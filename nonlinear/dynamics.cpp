#include "whipple/nonlinear/dynamics.hpp"

#include <cmath>

#include <Eigen/Geometry>  // cross products

namespace whipple {

template <class T>
void tree_geometry(const WhippleModel& model, const Vector8<T>& q, const LeanSteerRotations<T>& joints,
                   TreeState<T>& s) {
  tree_pose(model, q, joints, s.pose);
  angular_jacobians(s.pose, s.Jw);
  s.front = front_contact_direction(s.pose.n_F);
  s.p_CF = front_contact_point(model, s.pose, s.front);
}

template <class T>
std::array<Jacobian3x8<T>, 4> mass_centre_jacobians(const TreeState<T>& s) {
  return {point_jacobian(s.Jw.R, s.pose, s.pose.p_Ro), point_jacobian(s.Jw.B, s.pose, s.pose.p_Bo),
          point_jacobian(s.Jw.H, s.pose, s.pose.p_Ho), point_jacobian(s.Jw.F, s.pose, s.pose.p_Fo)};
}

template <class T>
void mass_terms(const WhippleModel& model, const TreeState<T>& s, MassTerms<T>& m) {
  m.M.setZero();
  m.Jv = mass_centre_jacobians(s);
  const std::array<detail::BodyView<T>, 4> bodies = detail::body_views(model, s);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const detail::BodyView<T>& b = bodies[i];
    const Jacobian3x8<T>& Jv = m.Jv[i];
    m.I_N[i] = detail::inertia_in_N(b);
    const Eigen::Matrix<T, 3, kCoordinateCount> IJw = m.I_N[i] * b.Jw;
    // The transposes stored column by column: Eigen's lazy product then reads the left factor
    // two rows at a time. Each entry is summed in the same order as from Jv.transpose(), so M
    // is the same to the bit, in about 60 % of the instructions (docs/nonlinear-model.md, "What
    // a run by IDA costs").
    const Eigen::Matrix<T, kCoordinateCount, 3> Jv_T = Jv.transpose(), Jw_T = b.Jw.transpose();
    m.M.noalias() += T(b.inertia.m) * (Jv_T * Jv);
    m.M.noalias() += Jw_T * IJw;
  }
}

template <class T>
Vector8<T> applied_forces(const WhippleModel& model, const TreeState<T>& s, const MassTerms<T>& m,
                          const GeneralizedInputs<T>& tau) {
  const double g = model.geometry().g;
  Vector8<T> f = Vector8<T>::Zero();
  const std::array<detail::BodyView<T>, 4> bodies = detail::body_views(model, s);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const detail::BodyView<T>& b = bodies[i];
    const detail::BodyLoads<T> loads = detail::body_loads(b, m.I_N[i], g);
    f.noalias() += m.Jv[i].transpose() * loads.force;
    f.noalias() += b.Jw.transpose() * loads.torque;
  }
  f[kPhi] += tau.T_phi;
  f[kDelta] += tau.T_delta;
  f[kThetaR] += tau.T_thetaR;
  return f;
}

template <class T>
DynamicsTerms<T> dynamics_terms(const WhippleModel& model, const TreeState<T>& s, const GeneralizedInputs<T>& tau) {
  MassTerms<T> m;
  mass_terms(model, s, m);
  DynamicsTerms<T> d;
  d.M = m.M;
  d.f = applied_forces(model, s, m, tau);
  d.G = constraint_jacobian(s);
  d.Phi = s.p_CF[2];
  return d;
}

TreeLoads tree_loads(const WhippleModel& model, const TreeState<double>& s) {
  const std::array<detail::BodyView<double>, 4> bodies = detail::body_views(model, s);
  const double g = model.geometry().g;
  return {detail::body_loads(bodies[0], g), detail::body_loads(bodies[1], g), detail::body_loads(bodies[2], g),
          detail::body_loads(bodies[3], g)};  // each built in its place, not copied
}

KaneTerms kane_terms(const WhippleModel& model, const TreeState<double>& s, const TreeLoads& loads,
                     const Eigen::Matrix<double, kCoordinateCount, 3>& N, const Vector8<double>& a_0,
                     const GeneralizedInputs<double>& tau) {
  // The bodies' velocities for each allowed motion N e_j (Jv N, Jw N column by column) and
  // for a_0 (Jv a_0, Jw a_0), by the tree's recursion; each built in its place in the array.
  const std::array<BodyVelocities<double>, 4> motion{
      body_velocities(s.pose, Vector8<double>(N.col(0))), body_velocities(s.pose, Vector8<double>(N.col(1))),
      body_velocities(s.pose, Vector8<double>(N.col(2))), body_velocities(s.pose, a_0)};
  KaneTerms k{Eigen::Matrix3d::Zero(), Eigen::Vector3d::Zero()};
  const std::array<detail::BodyView<double>, 4> bodies = detail::body_views(model, s);
  // Unrolled: the explicit path's right-hand side sums them at every evaluation.
#pragma GCC unroll 4
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const double m = bodies[b].inertia.m;
    std::array<Eigen::Vector3d, 4> Iw;
#pragma GCC unroll 4
    for (int j = 0; j < 4; ++j) Iw[j] = loads[b].I_N * motion[j].omega[b];
    // f - M a_0, body by body: the loads less the inertia of the accelerations a_0.
    const Eigen::Vector3d force = loads[b].force - m * motion[3].v[b];
    const Eigen::Vector3d torque = loads[b].torque - Iw[3];
#pragma GCC unroll 3
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d& v_i = motion[i].v[b];
      const Eigen::Vector3d& w_i = motion[i].omega[b];
#pragma GCC unroll 3
      for (int j = i; j < 3; ++j) k.mass(i, j) += m * v_i.dot(motion[j].v[b]) + w_i.dot(Iw[j]);
      k.force[i] += v_i.dot(force) + w_i.dot(torque);
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) k.mass(i, j) = k.mass(j, i);
  k.force.noalias() += tau.T_phi * N.row(kPhi).transpose() + tau.T_delta * N.row(kDelta).transpose() +
                       tau.T_thetaR * N.row(kThetaR).transpose();
  return k;
}

Vector8<double> generalized_residual(const WhippleModel& model, const TreeState<double>& s, const TreeLoads& loads,
                                     const Vector8<double>& u_dot, const GeneralizedInputs<double>& tau) {
  // Each body's momentum-balance residual: m Jv u' - force and I Jw u' - torque (the loads
  // hold the bias accelerations and gravity, body_loads), then projected on the joints.
  const std::array<detail::BodyView<double>, 4> bodies = detail::body_views(model, s);
  const BodyVelocities<double> acceleration = body_velocities(s.pose, u_dot);  // Jv u', Jw u'
  BodyWrenches<double> residual;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    residual.force[b] = bodies[b].inertia.m * acceleration.v[b] - loads[b].force;
    residual.torque[b] = loads[b].I_N * acceleration.omega[b] - loads[b].torque;
  }
  Vector8<double> r = generalized_forces(s.pose, residual);
  r[kPhi] -= tau.T_phi;
  r[kDelta] -= tau.T_delta;
  r[kThetaR] -= tau.T_thetaR;
  return r;
}

template <class T>
Energy<T> energy(const WhippleModel& model, const TreeState<T>& s, const Vector8<T>& u) {
  const ModelGeometry& g = model.geometry();
  const BodyVelocities<T> velocity = body_velocities(s.pose, u);  // Jv u of each body
  T twice_kinetic(0.0);
  int i = 0;
  for (const detail::BodyView<T>& b : detail::body_views(model, s)) {
    const Vector3<T> omega_body = b.R_N.transpose() * b.omega;  // omega . R I R^T omega, in the body's axes
    twice_kinetic +=
        T(b.inertia.m) * velocity.v[i++].squaredNorm() + omega_body.dot(b.inertia.I.template cast<T>() * omega_body);
  }
  const T potential = -T(g.g) * (T(g.R.m) * s.pose.p_Ro[2] + T(g.B.m) * s.pose.p_Bo[2] + T(g.H.m) * s.pose.p_Ho[2] +
                                 T(g.F.m) * s.pose.p_Fo[2]);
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
ContactForces<T> contact_forces(const WhippleModel& model, const TreeState<T>& s, const Vector8<T>& u_dot,
                                const ConstraintVector<T>& lambda) {
  const ModelGeometry& g = model.geometry();
  const Vector3<T> F_front(lambda[3], lambda[4], lambda[0]);
  const BodyVelocities<T> acceleration = body_velocities(s.pose, u_dot);  // Jv u' of each body
  Vector3<T> momentum_rate = Vector3<T>::Zero();
  int i = 0;
  for (const detail::BodyView<T>& b : detail::body_views(model, s)) {
    momentum_rate += T(b.inertia.m) * (acceleration.v[i++] + b.a_bias);
  }
  Vector3<T> F_rear(lambda[1], lambda[2], momentum_rate[2] - T(g.mT * g.g) - F_front[2]);
  return {in_heading_frame(s.pose.y_L, F_rear), in_heading_frame(s.pose.n_F, F_front)};
}

WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_DYNAMICS_INSTANTIATIONS, )

}  // namespace whipple
