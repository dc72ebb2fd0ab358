// The residual F(y, y') = 0 that IDA integrates, built on the model's Newton-Euler terms
// M u' = f + G^T lambda (nonlinear/dynamics.hpp). Templated on the scalar (double, ceres::Jet).
//
// A semi-explicit index-1 DAE in the full coordinates q and rates u
// (docs/nonlinear-model.md), with the rates split into independent ones u_I and dependent
// ones u_D (speed_partition.hpp):
//   r_q,i = q_i' - u_i        for the seven coordinates other than theta_B (differential),
//   r_q,thetaB = Phi(q)       the holonomic constraint (algebraic in theta_B),
//   r_c = G u                 the five velocity constraints (algebraic in u_D),
//   r_d = N^T (M a - f)       the Newton-Euler equations along the allowed motions
//                             (differential in u_I), with N = [I; -G_D^-1 G_I] (G N = 0) and
//   a = N u_I' + a_0          the accelerations that keep G u' + G_dot u = 0, a_0 = (0; -G_D^-1 G_dot u).
// N's columns are the motions the constraints allow, on which the contact forces G^T lambda
// do no work, so they drop out (Kane's equations with u_I as the generalized speeds). The
// dependent accelerations enter through a, never as u_D', so theta_B and u_D are algebraic in
// the strict sense and stay out of IDA's error test. The contact forces follow from the
// index-1 solve of constrained_accelerations.hpp.
#pragma once

#include "nonlinear/dae_layout.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple {

/// F(y, y') with generalized inputs tau (evaluated by the caller at (t, q, u)).
template <class T>
dae::Vector<T> dae_residual(const WhippleModel& model, const dae::Vector<T>& y,
                            const dae::Vector<T>& yp, const GeneralizedInputs<T>& tau,
                            const SpeedPartition& partition) {
  using namespace dae;
  const Vector8<T> q = y.template segment<8>(kQ);
  const Vector8<T> u = y.template segment<8>(kU);
  const Vector8<T> q_dot = yp.template segment<8>(kQ);
  const Vector8<T> u_dot = yp.template segment<8>(kU);

  const TreeState<T> state = tree_state(model, q, u);
  const DynamicsTerms<T> terms = dynamics_terms(model, state, tau);
  const AllowedMotions<T> motions = allowed_motions(
      terms.G, constraint_bias(model, state.pose, state.motion, state.front), partition);
  Eigen::Matrix<T, 3, 1> u_dot_independent;
  for (int j = 0; j < 3; ++j) u_dot_independent[j] = u_dot[partition.independent[j]];
  const Vector8<T> a = motions.N * u_dot_independent + motions.a_0;

  dae::Vector<T> r;
  r.template segment<8>(kQ) = q_dot - u;
  r(kQ + kThetaB) = terms.Phi;                                  // front contact height [m]
  r.template segment<5>(kU) = terms.G * u;                      // contact velocities [m/s]
  r.template segment<3>(kU + 5) = motions.N.transpose() * (terms.M * a - terms.f);  // [N m]
  return r;
}

}  // namespace whipple
