#include "ode_model.hpp"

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
  for (Kept& k : kept_) k.valid = false;  // x means other rates now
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

void OdeModel::unpack_into(const double* x, StateOnConstraints& s) {
  Vector8<double> q = free_coordinates(x);
  // Newton's start: the last pitch solved, carried to this (phi, delta) to first order.
  q[kThetaB] = theta_B_ + dtheta_dphi_ * (q[kPhi] - phi_) + dtheta_ddelta_ * (q[kDelta] - delta_);
  state_from_independent(model_, q, Eigen::Map<const Eigen::Vector3d>(x + kSpeeds), partition_, s);
  theta_B_ = s.q[kThetaB];
  phi_ = s.q[kPhi];
  delta_ = s.q[kDelta];
  dtheta_dphi_ = -s.G(0, kPhi) / s.G(0, kThetaB);  // G's row 0 is Phi_q (contact.hpp)
  dtheta_ddelta_ = -s.G(0, kDelta) / s.G(0, kThetaB);
}

StateOnConstraints OdeModel::unpack(const double* x) {
  StateOnConstraints s;
  unpack_into(x, s);
  return s;
}

const Evaluation& OdeModel::evaluate(double t, const double* x) { return kept_at(t, x).evaluation; }

OdeModel::Kept& OdeModel::kept_at(double t, const double* x) {
  for (int i = 0; i < 2; ++i) {
    Kept& k = kept_[i];
    if (k.valid && k.t == t && std::equal(k.x.begin(), k.x.end(), x)) {
      older_ = 1 - i;  // the other one is replaced next
      return k;
    }
  }
  Kept& slot = kept_[older_];
  older_ = 1 - older_;
  // Built in place (the state is a few kilobytes); a solve that throws leaves the slot invalid.
  slot.valid = false;
  Evaluation& e = slot.evaluation;
  unpack_into(x, e.state);
  e.tau = inputs_(t, e.state.q, e.state.u);
  const auto u_dot = kane_accelerations(model_, e.state.tree, e.state.motions, e.tau);
  if (!u_dot) throw NoConfigurationError("the mass matrix is singular on the allowed motions");
  e.u_dot = *u_dot;
  slot.t = t;
  slot.x = Eigen::Map<const Vector>(x);
  slot.valid = true;
  return slot;
}

void OdeModel::derivative(double t, const double* x, double* x_dot) {
  const Evaluation& e = kept_at(t, x).evaluation;
  for (int i = 0; i < kSpeeds; ++i) x_dot[i] = e.state.u[kFreeCoordinates[i]];  // q' = u
  for (int j = 0; j < 3; ++j) x_dot[kSpeeds + j] = e.u_dot[partition_.independent[j]];
}

}  // namespace whipple::ode
