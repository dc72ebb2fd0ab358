#include "dae_residual.hpp"

#include <cstring>

namespace whipple {

void DaeResidual::configure(const Vector8<double>& q, const SpeedPartition& partition) {
  // Bit for bit, not ==: the terms of -0.0 and 0.0 may differ in their last bits.
  if (configured_ && dependent_ == partition.dependent && std::memcmp(q_.data(), q.data(), sizeof(double) * 8) == 0)
    return;
  configured_ = false;  // until every term is that of q (a throw leaves them unusable)
  tree_geometry(model_, q, lean_steer_rotations(model_, q[kPhi], q[kDelta]), state_);
  G_ = constraint_jacobian(state_);
  motions_.factor(G_, partition);
  mass_terms(model_, state_, mass_);
  q_ = q;
  dependent_ = partition.dependent;
  configured_ = true;
}

dae::Vector<double> DaeResidual::operator()(const dae::Vector<double>& y, const dae::Vector<double>& yp,
                                            const GeneralizedInputs<double>& tau, const SpeedPartition& partition) {
  using namespace dae;
  const Vector8<double> q = y.segment<8>(kQ);
  const Vector8<double> u = y.segment<8>(kU);
  const Vector8<double> q_dot = yp.segment<8>(kQ);
  const Vector8<double> u_dot = yp.segment<8>(kU);

  configure(q, partition);
  state_.motion = tree_motion(state_.pose, u);
  const Vector8<double> f = applied_forces(model_, state_, mass_, tau);
  Eigen::Vector3d u_dot_independent;
  for (int j = 0; j < 3; ++j) u_dot_independent[j] = u_dot[partition.independent[j]];
  const Vector8<double> a = motions_.N() * u_dot_independent +
                            motions_.a_0(constraint_bias(model_, state_.pose, state_.motion, state_.front));

  dae::Vector<double> r;
  r.segment<8>(kQ) = q_dot - u;
  r(kQ + kThetaB) = state_.p_CF[2];  // Phi: front contact height [m]
  r.segment<5>(kU) = G_ * u;         // contact velocities [m/s]
  // With the assembled M and f. A product without M (body by body, as generalized_residual
  // is) is cheaper and agrees to rounding, but IDA's run follows its rounding: with this form
  // the section 8 run's |G u| at the output times stays within validate's limit rtol v, with a
  // body-by-body one it does not (docs/performance.md, "Settings chosen by measurement").
  r.segment<3>(kU + 5) = motions_.N().transpose() * (mass_.M * a - f);  // [N m]
  return r;
}

}  // namespace whipple
