#include "whipple/nonlinear/constrained_accelerations.hpp"

#include <Eigen/Cholesky>

#include "eom_linear_solve.hpp"

namespace whipple {

template <class T>
std::optional<Vector8<T>> rates_on_the_constraints(const WhippleModel& model, const Vector8<T>& q, const T& phi_dot,
                                                   const T& delta_dot, const T& theta_R_dot) {
  constexpr int kDependent[5] = {kXP, kYP, kPsi, kThetaB, kThetaF};
  Vector8<T> u = Vector8<T>::Zero();
  u[kPhi] = phi_dot;
  u[kDelta] = delta_dot;
  u[kThetaR] = theta_R_dot;
  const ConstraintJacobian<T> G = constraint_jacobian(tree_geometry(model, q));
  // G_dependent u_dependent = -G_chosen u_chosen.
  Eigen::Matrix<T, 5, 5> G_dependent;
  for (int j = 0; j < 5; ++j) G_dependent.col(j) = G.col(kDependent[j]);
  const auto u_dependent = detail::solve_dense<5>(G_dependent, ConstraintVector<T>(-(G * u)));
  if (!u_dependent) return std::nullopt;
  for (int j = 0; j < 5; ++j) u[kDependent[j]] = (*u_dependent)[j];
  return u;
}

template <class T>
std::optional<ConstrainedAccelerations<T>> constrained_accelerations(const WhippleModel& model,
                                                                     const TreeState<T>& state,
                                                                     const DynamicsTerms<T>& d) {
  Eigen::Matrix<T, 13, 13> A;
  A << d.M, d.G.transpose(), d.G, Eigen::Matrix<T, 5, 5>::Zero();
  Eigen::Matrix<T, 13, 1> b;
  b << d.f, -constraint_bias(model, state.pose, state.motion, state.front);
  const auto x = detail::solve_dense<13>(A, b);
  if (!x) return std::nullopt;
  return ConstrainedAccelerations<T>{x->template head<8>(), -x->template tail<5>()};
}

namespace {

std::optional<Vector8<double>> kane_accelerations(const WhippleModel& model, const TreeState<double>& state,
                                                  const TreeLoads& loads, const AllowedMotions& motions,
                                                  const GeneralizedInputs<double>& tau) {
  if (!motions.regular()) return std::nullopt;
  const Eigen::Matrix<double, kCoordinateCount, 3>& N = motions.N();
  const Vector8<double> a_0 = motions.a_0(constraint_bias(model, state.pose, state.motion, state.front));
  const KaneTerms kane = kane_terms(model, state, loads, N, a_0, tau);
  const Eigen::LLT<Eigen::Matrix3d> reduced_mass(kane.mass);
  if (reduced_mass.info() != Eigen::Success) return std::nullopt;
  return Vector8<double>(N * reduced_mass.solve(kane.force) + a_0);
}

/// G^T lambda = M u' - f read on the split's dependent rows, G_D^T lambda = r_D.
std::optional<ConstraintVector<double>> constraint_multipliers(const WhippleModel& model, const StateOnConstraints& s,
                                                               const TreeLoads& loads, const Vector8<double>& u_dot,
                                                               const GeneralizedInputs<double>& tau) {
  if (!s.motions.regular()) return std::nullopt;
  const Vector8<double> r = generalized_residual(model, s.tree, loads, u_dot, tau);
  ConstraintVector<double> r_D;
  for (int i = 0; i < 5; ++i) r_D[i] = r[s.motions.partition().dependent[i]];
  return s.motions.solve_transposed(r_D);
}

}  // namespace

std::optional<Vector8<double>> kane_accelerations(const WhippleModel& model, const TreeState<double>& state,
                                                  const AllowedMotions& motions, const GeneralizedInputs<double>& tau) {
  return kane_accelerations(model, state, tree_loads(model, state), motions, tau);
}

StateOnConstraints state_on_constraints(const WhippleModel& model, const Vector8<double>& q, const Vector8<double>& u,
                                        const SpeedPartition& partition) {
  const TreeState<double> tree = tree_state(model, q, u);
  const ConstraintJacobian<double> G = constraint_jacobian(tree);
  return StateOnConstraints{q, u, tree, G, AllowedMotions(G, partition)};
}

std::optional<ConstraintVector<double>> constraint_multipliers(const WhippleModel& model, const StateOnConstraints& s,
                                                               const Vector8<double>& u_dot,
                                                               const GeneralizedInputs<double>& tau) {
  return constraint_multipliers(model, s, tree_loads(model, s.tree), u_dot, tau);
}

std::optional<ConstrainedAccelerations<double>> constrained_accelerations(const WhippleModel& model,
                                                                          const StateOnConstraints& s,
                                                                          const GeneralizedInputs<double>& tau) {
  const TreeLoads loads = tree_loads(model, s.tree);  // shared by both solves
  const auto u_dot = kane_accelerations(model, s.tree, loads, s.motions, tau);
  if (!u_dot) return std::nullopt;
  const auto lambda = constraint_multipliers(model, s, loads, *u_dot, tau);
  if (!lambda) return std::nullopt;
  return ConstrainedAccelerations<double>{*u_dot, *lambda};
}

WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_CONSTRAINED_ACCELERATIONS_INSTANTIATIONS, )

}  // namespace whipple
