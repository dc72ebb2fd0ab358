#include "dae_residual.hpp"

namespace whipple {

template <class T>
dae::Vector<T> dae_residual(const WhippleModel& model, const dae::Vector<T>& y, const dae::Vector<T>& yp,
                            const GeneralizedInputs<T>& tau, const SpeedPartition& partition) {
  using namespace dae;
  const Vector8<T> q = y.template segment<8>(kQ);
  const Vector8<T> u = y.template segment<8>(kU);
  const Vector8<T> q_dot = yp.template segment<8>(kQ);
  const Vector8<T> u_dot = yp.template segment<8>(kU);

  const TreeState<T> state = tree_state(model, q, u);
  const DynamicsTerms<T> terms = dynamics_terms(model, state, tau);
  const ConstraintJacobian<T>& G = terms.G;
  const AllowedMotions motions(G, partition);
  Eigen::Matrix<T, 3, 1> u_dot_independent;
  for (int j = 0; j < 3; ++j) u_dot_independent[j] = u_dot[partition.independent[j]];
  const Vector8<T> a =
      motions.N() * u_dot_independent + motions.a_0(constraint_bias(model, state.pose, state.motion, state.front));

  dae::Vector<T> r;
  r.template segment<8>(kQ) = q_dot - u;
  r(kQ + kThetaB) = state.p_CF[2];    // Phi: front contact height [m]
  r.template segment<5>(kU) = G * u;  // contact velocities [m/s]
  // With the assembled M and f. A product without M (body by body, as generalized_residual
  // is) is cheaper and agrees to rounding, but IDA's run follows its rounding: with this form
  // the section 8 run's |G u| at the output times stays within validate's limit rtol v, with a
  // body-by-body one it does not (docs/performance.md, "Settings chosen by measurement").
  r.template segment<3>(kU + 5) = motions.N().transpose() * (terms.M * a - terms.f);  // [N m]
  return r;
}

template dae::Vector<double> dae_residual(const WhippleModel&, const dae::Vector<double>&, const dae::Vector<double>&,
                                          const GeneralizedInputs<double>&, const SpeedPartition&);

}  // namespace whipple
