#include "nonlinear/ode_model.hpp"

#include <algorithm>
#include <utility>

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple::ode {

OdeModel::OdeModel(const WhippleModel& model, const SpeedPartition& partition, double theta_B, Inputs inputs)
    : model_(model), partition_(partition), inputs_(std::move(inputs)), theta_B_(theta_B) {}

void OdeModel::set_partition(const SpeedPartition& partition) {
  partition_ = partition;
  for (Kept& k : kept_) k.evaluation.reset();  // x means other rates now
}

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

StateOnConstraints OdeModel::unpack(const double* x) {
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
  return StateOnConstraints{q, u, tree, G, motions};
}

const Evaluation& OdeModel::evaluate(double t, const double* x) {
  for (const Kept& k : kept_) {
    if (k.evaluation && k.t == t && std::equal(k.x.begin(), k.x.end(), x)) return *k.evaluation;
  }
  Kept& slot = kept_[older_];
  older_ = 1 - older_;
  slot.evaluation.reset();  // a solve that throws leaves nothing kept
  StateOnConstraints s = unpack(x);
  const GeneralizedInputs<double> tau = inputs_(t, s.q, s.u);
  const auto u_dot = kane_accelerations(model_, s.tree, s.motions, tau);
  if (!u_dot) throw NoConfigurationError("the mass matrix is singular on the allowed motions");
  slot.evaluation = Evaluation{std::move(s), tau, *u_dot};
  slot.t = t;
  slot.x = Eigen::Map<const Vector>(x);
  return *slot.evaluation;
}

void OdeModel::derivative(double t, const double* x, double* x_dot) {
  const Evaluation& e = evaluate(t, x);
  for (int i = 0; i < kSpeeds; ++i) x_dot[i] = e.state.u[kFreeCoordinates[i]];  // q' = u
  for (int j = 0; j < 3; ++j) x_dot[kSpeeds + j] = e.u_dot[partition_.independent[j]];
}

}  // namespace whipple::ode
