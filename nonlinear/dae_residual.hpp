// The residual F(y, y') = 0 that IDA integrates, built on the model's Newton-Euler terms
// M u' = f + G^T lambda (nonlinear/dynamics.hpp). Templated on the scalar (double, ceres::Jet).
//
// Stabilized index-2 form of Gear, Gupta and Leimkuhler (1985): the velocity-level
// constraints G u = 0 (holonomic one differentiated, nonholonomic ones as they are) are
// imposed together with the position-level holonomic constraint Phi = 0, whose multiplier
// mu enters the kinematic equation. On exact solutions mu = 0, so q' = u; numerically mu
// absorbs the drift that integrating G u = 0 alone would leave in Phi. This is the form of
// SUNDIALS' examples/ida/serial/idaSlCrank_dns.c.
#pragma once

#include "nonlinear/dae_layout.hpp"
#include "nonlinear/dynamics.hpp"

namespace whipple {

/// Which equations hold the constraint rows.
enum class DaeForm {
  /// r_l = G u, r_m = Phi: the form IDA integrates (algebraic variables lambda, mu).
  stabilized_index2,
  /// r_l = G u' + (d/dt G) u, r_m = Phi_q q': the constraints differentiated once more, for
  /// IDACalcIC only. In the index-2 form the constraint rows depend on neither y' nor the
  /// multipliers, so the matrix IDACalcIC(IDA_YA_YDP_INIT) factors would be singular; here
  /// it is [[I 0 0 -Phi_q^T] [0 M -G^T 0] [0 G 0 0] [Phi_q 0 0 0]], regular when G has full
  /// rank. On a state with Phi = 0 and G u = 0 both forms have the same solution.
  index1_for_initialization,
};

/// F(y, y') for the given form and generalized inputs tau (evaluated by the caller at (t, q, u)).
template <class T>
dae::Vector<T> dae_residual(const WhippleModel& model, const dae::Vector<T>& y,
                            const dae::Vector<T>& yp, const GeneralizedInputs<T>& tau,
                            DaeForm form = DaeForm::stabilized_index2) {
  using namespace dae;
  const Vector8<T> q = y.template segment<8>(kQ);
  const Vector8<T> u = y.template segment<8>(kU);
  const Eigen::Matrix<T, 5, 1> lambda = y.template segment<5>(kLambda);
  const T mu = y(kMu);
  const Vector8<T> q_dot = yp.template segment<8>(kQ);
  const Vector8<T> u_dot = yp.template segment<8>(kU);

  const TreeState<T> state = tree_state(model, q, u);
  const DynamicsTerms<T> terms = dynamics_terms(model, state, tau);
  const auto Phi_q = terms.G.row(0).transpose();  // holonomic row of G (design note)

  dae::Vector<T> r;
  r.template segment<8>(kQ) = q_dot - u - Phi_q * mu;                           // r_q
  r.template segment<8>(kU) = terms.M * u_dot - terms.f - terms.G.transpose() * lambda;  // r_u
  if (form == DaeForm::stabilized_index2) {
    r.template segment<5>(kLambda) = terms.G * u;  // r_l: contact velocities
    r(kMu) = terms.Phi;                            // r_m: front contact height
  } else {
    r.template segment<5>(kLambda) = terms.G * u_dot + constraint_bias(model, state.pose, state.motion, state.front);
    r(kMu) = Phi_q.dot(q_dot);
  }
  return r;
}

}  // namespace whipple
