// Newton-Euler dynamics of the Whipple bicycle (sections 3-4), projected onto the tree.
//
// Formulation: the linear and angular momentum balance of each of the four rigid bodies
// (R, B, H, F) about its mass centre,
//   m_i a_i = m_i g z + F_i,   I_i alpha_i + omega_i x I_i omega_i = M_i,
// with a_i = Jv_i u' + (Jv_i)' u and alpha_i = Jw_i u' + (Jw_i)' u from the open-chain tree
// (kinematics.hpp). The ideal hinge reactions (rear axle, steer axis, front axle) do no work
// on the tree's motions and are eliminated by projecting each body's balance onto them, i.e.
// premultiplying by the transpose of its velocity Jacobians (TMT / Kane form). The five
// contact-force components that the ground applies to the wheels are kept as Lagrange
// multipliers lambda on the constraint rows G (contact.hpp):
//   M(q) u' = f(q, u, t) + G(q)^T lambda,
//   M = sum_i Jv_i^T m_i Jv_i + Jw_i^T I_i Jw_i,
//   f = sum_i Jv_i^T m_i (g z - (Jv_i)' u) - Jw_i^T (I_i (Jw_i)' u + omega_i x I_i omega_i) + tau.
// lambda = (front z, rear x, rear y, front x, front y), N components, force on the wheel.
// The rear normal force is not a multiplier (the rear contact is on the ground by the choice
// of coordinates); it follows from the whole bicycle's linear momentum balance.
// Defined in dynamics.cpp, compiled there for the scalars of scalar.hpp.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "whipple/nonlinear/contact.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/kinematics.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/scalar.hpp"

namespace whipple {

/// Applied inputs as generalized forces (their values at the current t, q, u).
template <class T>
struct GeneralizedInputs {
  T T_phi = T(0.0);     ///< lean torque on the rear frame about the lean axis x_Y [N m]
  T T_delta = T(0.0);   ///< steer torque, on H and -T_delta on B, about the steer axis [N m]
  T T_thetaR = T(0.0);  ///< rear drive torque, on R and its reaction on B, about the axle [N m]
};

/// The terms of M u' = f + G^T lambda, G u = 0, Phi = 0 at one state.
template <class T>
struct DynamicsTerms {
  Eigen::Matrix<T, kCoordinateCount, kCoordinateCount> M;  ///< mass matrix (symmetric)
  Vector8<T> f;             ///< generalized applied, gravity and velocity-dependent forces
  ConstraintJacobian<T> G;  ///< constraint rows, see contact.hpp (row 0 = Phi_q)
  T Phi;                    ///< holonomic constraint: height of the front contact [m]
};

/// Everything the dynamics needs from the tree at one (q, u), computed once.
template <class T>
struct TreeState {
  TreePose<T> pose;                ///< poses
  AngularJacobians<T> Jw;          ///< angular velocity Jacobians
  TreeMotion<T> motion;            ///< angular velocities and bias accelerations
  FrontContactDirection<T> front;  ///< front contact direction
  Vector3<T> p_CF;                 ///< front geometric contact point
};

/// The part of a tree state that depends on q alone, into `s` in place (its `motion` left as
/// it was until tree_motion(s.pose, u) sets it): a tree state is some 1,600 bytes, and the
/// explicit path's right-hand side builds one where it keeps it at every evaluation
/// (docs/performance.md, "What the right-hand side costs"). The bodies' velocities come from
/// the tree's recursion (body_velocities), so no sum but the assembled M and f needs the 3 x 8
/// mass-centre Jacobians (mass_centre_jacobians below).
template <class T>
void tree_geometry(const WhippleModel& model, const Vector8<T>& q, const LeanSteerRotations<T>& joints,
                   TreeState<T>& s);

/// The same as a new tree state, `motion` unset.
template <class T>
TreeState<T> tree_geometry(const WhippleModel& model, const Vector8<T>& q, const LeanSteerRotations<T>& joints) {
  TreeState<T> s;
  tree_geometry(model, q, joints, s);
  return s;
}

template <class T>
TreeState<T> tree_geometry(const WhippleModel& model, const Vector8<T>& q) {
  return tree_geometry(model, q, lean_steer_rotations(model, q[kPhi], q[kDelta]));
}

/// The mass-centre velocity Jacobians Jv of the four bodies, in the order R, B, H, F.
template <class T>
std::array<Jacobian3x8<T>, 4> mass_centre_jacobians(const TreeState<T>& s);

/// G(q) of a tree state (constraint_jacobian, contact.hpp).
template <class T>
ConstraintJacobian<T> constraint_jacobian(const TreeState<T>& s) {
  return constraint_jacobian(s.pose, s.Jw, s.p_CF);
}

template <class T>
TreeState<T> tree_state(const WhippleModel& model, const Vector8<T>& q, const Vector8<T>& u) {
  TreeState<T> s = tree_geometry(model, q);
  s.motion = tree_motion(s.pose, u);
  return s;
}

namespace detail {

/// One body's view of the tree state, for the per-body sums.
template <class T>
struct BodyView {
  const RigidBodyInertia& inertia;  ///< mass and inertia in the body-fixed axes R_N
  const Matrix3<T>& R_N;            ///< axes the inertia is given in (B or H)
  const Jacobian3x8<T>& Jw;         ///< angular velocity Jacobian
  const Vector3<T>& a_bias;         ///< mass-centre bias acceleration
  const Vector3<T>& alpha_bias;     ///< bias angular acceleration
  const Vector3<T>& omega;          ///< angular velocity
};

template <class T>
std::array<BodyView<T>, 4> body_views(const WhippleModel& model, const TreeState<T>& s) {
  const ModelGeometry& g = model.geometry();
  const TreeMotion<T>& m = s.motion;
  return {BodyView<T>{g.R, s.pose.R_NB, s.Jw.R, m.a_Ro, m.alpha_R, m.w_R},
          BodyView<T>{g.B, s.pose.R_NB, s.Jw.B, m.a_Bo, m.alpha_B, m.w_B},
          BodyView<T>{g.H, s.pose.R_NH, s.Jw.H, m.a_Ho, m.alpha_H, m.w_H},
          BodyView<T>{g.F, s.pose.R_NH, s.Jw.F, m.a_Fo, m.alpha_F, m.w_F}};
}

/// I in N components: R I R^T, with R I formed without the products by I's zero entries (the
/// products of inertia I_xy = I_yz = 0 of every body, by the lateral symmetry of (3.1):
/// model.cpp), which add nothing but zeros.
template <class T>
Matrix3<T> inertia_in_N(const BodyView<T>& b) {
  const Eigen::Matrix3d& I = b.inertia.I;
  const Matrix3<T>& R = b.R_N;
  Matrix3<T> RI;
  for (int i = 0; i < 3; ++i) {
    RI(i, 0) = R(i, 0) * T(I(0, 0)) + R(i, 2) * T(I(2, 0));
    RI(i, 1) = R(i, 1) * T(I(1, 1));
    RI(i, 2) = R(i, 0) * T(I(0, 2)) + R(i, 2) * T(I(2, 2));
  }
  return RI * R.transpose();
}

/// A body's applied and bias terms of its momentum balance at u' = 0: the force
/// m (g z - a_bias) and the torque -(I alpha_bias + omega x I omega), with I in N components.
template <class T>
struct BodyLoads {
  Matrix3<T> I_N;
  Vector3<T> force;
  Vector3<T> torque;
};

/// The same with the body's inertia in N already computed (inertia_in_N).
template <class T>
BodyLoads<T> body_loads(const BodyView<T>& b, const Matrix3<T>& I_N, double g) {
  BodyLoads<T> loads{I_N, -T(b.inertia.m) * b.a_bias, Vector3<T>::Zero()};
  loads.force[2] += T(b.inertia.m) * T(g);
  loads.torque = -(loads.I_N * b.alpha_bias + b.omega.cross(loads.I_N * b.omega));
  return loads;
}

template <class T>
BodyLoads<T> body_loads(const BodyView<T>& b, double g) {
  return body_loads(b, inertia_in_N(b), g);
}

}  // namespace detail

/// Each body's inertia in N and loads (body_loads), in the order of body_views: computed
/// once for Kane's terms and the generalized residual (M u' - f) of the same state.
using TreeLoads = std::array<detail::BodyLoads<double>, 4>;
TreeLoads tree_loads(const WhippleModel& model, const TreeState<double>& s);

/// Kane's equations for a rate split: with u' = N u_I' + a_0 on the constraints,
///   (N^T M N) u_I' = N^T (f - M a_0),
/// summed body by body from each body's velocities for the allowed motions N e_j and for a_0
/// (body_velocities in kinematics.hpp: the columns of Jv N and Jw N by the tree's recursion)
/// without forming M and f (8 x 8 and 8): the explicit integrator's right-hand side.
struct KaneTerms {
  Eigen::Matrix3d mass;   ///< N^T M N
  Eigen::Vector3d force;  ///< N^T (f - M a_0)
};
KaneTerms kane_terms(const WhippleModel& model, const TreeState<double>& s, const TreeLoads& loads,
                     const Eigen::Matrix<double, kCoordinateCount, 3>& N, const Vector8<double>& a_0,
                     const GeneralizedInputs<double>& tau);

/// M u' - f at a tree state for accelerations u_dot and inputs tau: the bodies'
/// momentum-balance residuals projected on the joints by the tree's backward recursion
/// (generalized_forces in kinematics.hpp), without forming M or the mass-centre Jacobians.
Vector8<double> generalized_residual(const WhippleModel& model, const TreeState<double>& s, const TreeLoads& loads,
                                     const Vector8<double>& u_dot, const GeneralizedInputs<double>& tau);

/// The terms of M u' = f + G^T lambda that depend on q alone: M, with the mass-centre
/// Jacobians and the inertias in N that f is summed with too.
template <class T>
struct MassTerms {
  Eigen::Matrix<T, kCoordinateCount, kCoordinateCount> M;  ///< mass matrix (symmetric)
  std::array<Jacobian3x8<T>, 4> Jv;                        ///< mass_centre_jacobians, R, B, H, F
  std::array<Matrix3<T>, 4> I_N;                           ///< each body's inertia in N, R, B, H, F
};

/// M and its parts from the tree state's pose and angular Jacobians (its motion unused), into
/// `m` in place: the DAE's residual keeps them while q stays (simulation/dae_residual.hpp).
template <class T>
void mass_terms(const WhippleModel& model, const TreeState<T>& s, MassTerms<T>& m);

/// f at the tree state (its motion set) with inputs tau, from the mass terms of its q.
template <class T>
Vector8<T> applied_forces(const WhippleModel& model, const TreeState<T>& s, const MassTerms<T>& m,
                          const GeneralizedInputs<T>& tau);

/// M, f, G and Phi from a tree state (see the header comment for the formulation).
template <class T>
DynamicsTerms<T> dynamics_terms(const WhippleModel& model, const TreeState<T>& s, const GeneralizedInputs<T>& tau);

/// M, f, G and Phi at (q, u) with generalized inputs tau.
template <class T>
DynamicsTerms<T> dynamics_terms(const WhippleModel& model, const Vector8<T>& q, const Vector8<T>& u,
                                const GeneralizedInputs<T>& tau) {
  return dynamics_terms(model, tree_state(model, q, u), tau);
}

/// Kinetic and potential energy (potential zero with every mass centre on the ground).
template <class T>
struct Energy {
  T kinetic;    ///< sum of m v^2 / 2 + omega . I omega / 2 [J]
  T potential;  ///< V = -sum m_i g z_i (z down) [J]
  T total() const { return kinetic + potential; }
};

template <class T>
Energy<T> energy(const WhippleModel& model, const TreeState<T>& s, const Vector8<T>& u);

template <class T>
Energy<T> energy(const WhippleModel& model, const Vector8<T>& q, const Vector8<T>& u) {
  return energy(model, tree_state(model, q, u), u);
}

/// A contact force on one wheel in its heading frame.
template <class T>
struct WheelContactForce {
  T longitudinal;  ///< along the wheel plane's ground line, forward (axle x N z) [N]
  T lateral;       ///< along N z x longitudinal (to the right of the heading) [N]
  T normal;        ///< upward force of the ground on the wheel (-N z component) [N]
};

/// The ground's forces on both wheels.
template <class T>
struct ContactForces {
  WheelContactForce<T> rear;   ///< on the rear wheel at P
  WheelContactForce<T> front;  ///< on the front wheel at its contact
};

/// Contact forces from the multipliers lambda (front z, rear x, rear y, front x, front y)
/// and, for the rear normal force, the whole bicycle's linear momentum balance
///   sum_i m_i a_i = m_T g z + F_rear + F_front at (q, u, u').
template <class T>
ContactForces<T> contact_forces(const WhippleModel& model, const TreeState<T>& s, const Vector8<T>& u_dot,
                                const ConstraintVector<T>& lambda);

template <class T>
ContactForces<T> contact_forces(const WhippleModel& model, const Vector8<T>& q, const Vector8<T>& u,
                                const Vector8<T>& u_dot, const ConstraintVector<T>& lambda) {
  return contact_forces(model, tree_state(model, q, u), u_dot, lambda);
}

#define WHIPPLE_DYNAMICS_INSTANTIATIONS(prefix, T)                                                             \
  prefix template void tree_geometry(const WhippleModel&, const Vector8<T>&, const LeanSteerRotations<T>&,     \
                                     TreeState<T>&);                                                           \
  prefix template std::array<Jacobian3x8<T>, 4> mass_centre_jacobians(const TreeState<T>&);                    \
  prefix template void mass_terms(const WhippleModel&, const TreeState<T>&, MassTerms<T>&);                    \
  prefix template Vector8<T> applied_forces(const WhippleModel&, const TreeState<T>&, const MassTerms<T>&,     \
                                            const GeneralizedInputs<T>&);                                      \
  prefix template DynamicsTerms<T> dynamics_terms(const WhippleModel&, const TreeState<T>&,                    \
                                                  const GeneralizedInputs<T>&);                                \
  prefix template Energy<T> energy(const WhippleModel&, const TreeState<T>&, const Vector8<T>&);               \
  prefix template ContactForces<T> contact_forces(const WhippleModel&, const TreeState<T>&, const Vector8<T>&, \
                                                  const ConstraintVector<T>&);
WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_DYNAMICS_INSTANTIATIONS, extern)

}  // namespace whipple
