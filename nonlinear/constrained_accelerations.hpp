// The accelerations and contact-force multipliers of a state on the constraints, from the
// Newton-Euler equations with the acceleration-level constraints (dynamics.hpp):
//   [M  G^T] [ u'     ]   [ f        ]
//   [G  0  ] [-lambda ] = [ -G_dot u ].
// The one index-1 solve that the equations of motion (eom.hpp), the trajectory samples and
// the simulation's lift-off events share (docs/nonlinear-model.md, "Contact forces").
#pragma once

#include <optional>

#include <Eigen/Core>

#include "nonlinear/dynamics.hpp"
#include "nonlinear/eom_linear_solve.hpp"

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

}  // namespace whipple
