#include "nonlinear/ode_model.hpp"

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple::ode {

OdeModel::OdeModel(const WhippleModel& model, const SpeedPartition& partition, double theta_B)
    : model_(model), partition_(partition), theta_B_(theta_B) {}



Vector OdeModel::pack(const Vector8<double>& q, const Vector8<double>& u) const {
  Vector x;
  for (int i = 0; i < kSpeeds; ++i) x[i] = q[kFreeCoordinates[i]];
  for (int j = 0; j < 3; ++j) x[kSpeeds + j] = u[partition_.independent[j]];
  return x;
}

namespace {
Vector8<double> free_coordinates(const double* x) {
  Vector8<double> q = Vector8<double>::Zero();
  for (int i = 0; i < kSpeeds; ++i) q[kFreeCoordinates[i]] = x[i];
  return q;
}
}  // namespace

FullState OdeModel::unpack(const double* x) {
  Vector8<double> q = free_coordinates(x);
  const double guess = theta_B_ + dtheta_dphi_ * (q[kPhi] - phi_) + dtheta_ddelta_ * (q[kDelta] - delta_);
  theta_B_ = solve_pitch_from(model_, q[kPhi], q[kDelta], guess);  // Phi(q) = 0
  q[kThetaB] = theta_B_;
  TreeState<double> tree = tree_configuration(model_, q);
  const ConstraintJacobian<double> G = constraint_jacobian(tree.pose, tree.Jw, tree.p_CF);
  phi_ = q[kPhi];
  delta_ = q[kDelta];
  dtheta_dphi_ = -G(0, kPhi) / G(0, kThetaB);  // G's row 0 is Phi_q (contact.hpp)
  dtheta_ddelta_ = -G(0, kDelta) / G(0, kThetaB);
  AllowedMotions motions(G, partition_);
  if (!motions.regular()) throw NoConfigurationError("the rate split's dependent block of G is singular");
  const Vector8<double> u = motions.N() * Eigen::Map<const Eigen::Vector3d>(x + kSpeeds);  // G u = 0
  tree.motion = tree_motion(tree.pose, u);
  return FullState{q, u, tree, motions};
}

void OdeModel::write_derivative(const FullState& s, const GeneralizedInputs<double>& tau,
                                double* x_dot) const {
  const auto u_dot = kane_accelerations(model_, s.tree, s.motions, tau);
  if (!u_dot) throw NoConfigurationError("the mass matrix is singular on the allowed motions");
  for (int i = 0; i < kSpeeds; ++i) x_dot[i] = s.u[kFreeCoordinates[i]];               // q' = u
  for (int j = 0; j < 3; ++j) x_dot[kSpeeds + j] = (*u_dot)[partition_.independent[j]];
}

}  // namespace whipple::ode
