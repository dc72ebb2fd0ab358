// The residual F(y, y') = 0 that IDA integrates, built on the model's Newton-Euler terms
// M u' = f + G^T lambda (whipple/nonlinear/dynamics.hpp). Defined in dae_residual.cpp.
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

#include <array>

#include "dae_layout.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple {

/// F(y, y') with generalized inputs tau (evaluated by the caller at (t, q, u)), keeping what
/// depends on q and the split alone (the tree's geometry, G and its factors, M) from its last
/// evaluation: an evaluation at the same q, to the bit, and the same split reuses it, as the
/// Jacobian's differences in the rates do (half its columns, dae_jacobian.hpp). The reused
/// terms are those the evaluation would compute, so F is the same to the bit either way.
class DaeResidual {
 public:
  explicit DaeResidual(const WhippleModel& model) : model_(model) {}
  dae::Vector<double> operator()(const dae::Vector<double>& y, const dae::Vector<double>& yp,
                                 const GeneralizedInputs<double>& tau, const SpeedPartition& partition);

 private:
  /// The terms of q and the split into the kept ones, in place (a tree state is some 1,600 bytes).
  void configure(const Vector8<double>& q, const SpeedPartition& partition);

  const WhippleModel& model_;
  bool configured_ = false;  ///< whether the terms below are those of q_ and dependent_
  Vector8<double> q_;
  std::array<int, 5> dependent_{};
  TreeState<double> state_;  ///< its motion set at every evaluation
  ConstraintJacobian<double> G_;
  AllowedMotions motions_;
  MassTerms<double> mass_;
};

}  // namespace whipple
