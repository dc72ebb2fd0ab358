// The residual F(y, y') = 0 that IDA integrates, built on the model's Newton-Euler terms
// M u' = f + G^T lambda (whipple/nonlinear/dynamics.hpp). Templated on the scalar, defined in dae_residual.cpp.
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

#include "dae_layout.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple {

/// F(y, y') with generalized inputs tau (evaluated by the caller at (t, q, u)).
template <class T>
dae::Vector<T> dae_residual(const WhippleModel& model, const dae::Vector<T>& y, const dae::Vector<T>& yp,
                            const GeneralizedInputs<T>& tau, const SpeedPartition& partition);

// In double only: IDA integrates in double (dae_residual.cpp).
extern template dae::Vector<double> dae_residual(const WhippleModel&, const dae::Vector<double>&,
                                                 const dae::Vector<double>&, const GeneralizedInputs<double>&,
                                                 const SpeedPartition&);

}  // namespace whipple
