#include "whipple/nonlinear/constrained_accelerations.hpp"

#include <cmath>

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

/// x with A x = b for a symmetric 3 x 3 A by its Cholesky factor A = L L^T, written out in
/// the order of Eigen's LLT (its unblocked factorization, the triangular solves by rows),
/// whose factorization takes its general loops at this size; std::nullopt where A is not
/// numerically positive definite (a pivot not above zero: Eigen's test, a NaN passed on).
std::optional<Eigen::Vector3d> cholesky_solve(const Eigen::Matrix3d& A, const Eigen::Vector3d& b) {
  const double d0 = A(0, 0);
  if (d0 <= 0.0) return std::nullopt;
  const double l00 = std::sqrt(d0);
  const double l10 = A(1, 0) / l00, l20 = A(2, 0) / l00;
  const double d1 = A(1, 1) - l10 * l10;
  if (d1 <= 0.0) return std::nullopt;
  const double l11 = std::sqrt(d1);
  const double l21 = (A(2, 1) - l20 * l10) / l11;
  const double d2 = A(2, 2) - (l20 * l20 + l21 * l21);
  if (d2 <= 0.0) return std::nullopt;
  const double l22 = std::sqrt(d2);
  const double y0 = b[0] / l00;
  const double y1 = (b[1] - y0 * l10) / l11;
  const double y2 = (b[2] - (l20 * y0 + l21 * y1)) / l22;
  const double x2 = y2 / l22;
  const double x1 = (y1 - l21 * x2) / l11;
  const double x0 = (y0 - (l10 * x1 + l20 * x2)) / l00;
  return Eigen::Vector3d(x0, x1, x2);
}

std::optional<Vector8<double>> kane_accelerations(const WhippleModel& model, const TreeState<double>& state,
                                                  const TreeLoads& loads, const AllowedMotions& motions,
                                                  const GeneralizedInputs<double>& tau) {
  if (!motions.regular()) return std::nullopt;
  const Eigen::Matrix<double, kCoordinateCount, 3>& N = motions.N();
  const Vector8<double> a_0 = motions.a_0(constraint_bias(model, state.pose, state.motion, state.front));
  const KaneTerms kane = kane_terms(model, state, loads, N, a_0, tau);
  const std::optional<Eigen::Vector3d> u_I_dot = cholesky_solve(kane.mass, kane.force);  // N^T M N positive definite
  if (!u_I_dot) return std::nullopt;
  return Vector8<double>(N * *u_I_dot + a_0);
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
