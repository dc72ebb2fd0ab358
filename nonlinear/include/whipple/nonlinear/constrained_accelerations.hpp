// The accelerations and contact-force multipliers of a state on the constraints, from the
// Newton-Euler equations with the acceleration-level constraints (dynamics.hpp):
//   [M  G^T] [ u'     ]   [ f        ]
//   [G  0  ] [-lambda ] = [ -G_dot u ].
// Solved whole for the equations of motion (eom.hpp), and by Kane's equations for a rate split
// for the simulation's samples and lift-off events (docs/nonlinear-model.md, "Contact forces").
#pragma once

#include <optional>

#include <Eigen/Core>

#include <Eigen/Cholesky>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/eom_linear_solve.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple {

template <class T>
struct ConstrainedAccelerations {
  Vector8<T> u_dot;             ///< the eight accelerations
  ConstraintVector<T> lambda;   ///< multipliers, ordered like G's rows [N]
};

/// The solve at a tree state with its dynamics terms; std::nullopt where the matrix is
/// singular: G rank deficient, or M singular on the constraints' null space.
template <class T>
std::optional<ConstrainedAccelerations<T>> constrained_accelerations(
    const WhippleModel& model, const TreeState<T>& state, const DynamicsTerms<T>& d) {
  Eigen::Matrix<T, 13, 13> A;
  A << d.M, d.G.transpose(), d.G, Eigen::Matrix<T, 5, 5>::Zero();
  Eigen::Matrix<T, 13, 1> b;
  b << d.f, -constraint_bias(model, state.pose, state.motion, state.front);
  const auto x = detail::solve_dense<13>(A, b);
  if (!x) return std::nullopt;
  return ConstrainedAccelerations<T>{x->template head<8>(), -x->template tail<5>()};
}

/// The same accelerations and multipliers by Kane's equations for a rate split
/// (dae_residual.hpp): u' = N u_I' + a_0 with (N^T M N) u_I' = N^T (f - M a_0), then
/// lambda = (G G^T)^-1 G (M u' - f). Three and five unknowns instead of thirteen: about four
/// times cheaper, for the lift-off events that IDA evaluates at every step. Agrees with the
/// solve above to rounding (test_nonlinear_eom); std::nullopt where N^T M N or G G^T is
/// not numerically positive definite.
inline std::optional<ConstrainedAccelerations<double>> constrained_accelerations(
    const WhippleModel& model, const TreeState<double>& state, const DynamicsTerms<double>& d,
    const SpeedPartition& partition) {
  const AllowedMotions<double> motions = allowed_motions(
      d.G, constraint_bias(model, state.pose, state.motion, state.front), partition);
  const Eigen::LLT<Eigen::Matrix3d> reduced_mass(motions.N.transpose() * d.M * motions.N);
  if (reduced_mass.info() != Eigen::Success) return std::nullopt;
  const Eigen::Vector3d u_dot_independent =
      reduced_mass.solve(motions.N.transpose() * (d.f - d.M * motions.a_0));
  const Vector8<double> u_dot = motions.N * u_dot_independent + motions.a_0;
  const Eigen::LLT<Eigen::Matrix<double, 5, 5>> GGt(d.G * d.G.transpose());
  if (GGt.info() != Eigen::Success) return std::nullopt;
  return ConstrainedAccelerations<double>{u_dot, GGt.solve(d.G * (d.M * u_dot - d.f))};
}

}  // namespace whipple
