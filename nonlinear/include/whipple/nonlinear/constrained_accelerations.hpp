// The constrained dynamics in one place: the rates that the rolling constraints leave free,
// and the accelerations and contact-force multipliers of a state on the constraints, from the
// Newton-Euler equations with the acceleration-level constraints (dynamics.hpp):
//   [M  G^T] [ u'     ]   [ f        ]
//   [G  0  ] [-lambda ] = [ -G_dot u ].
// Solved whole for the equations of motion (eom.hpp), and by Kane's equations for a rate split
// for the simulation's samples and lift-off events (docs/nonlinear-model.md, "Contact forces").
// Defined in constrained_accelerations.cpp, the whole solve compiled there for the scalars of
// scalar.hpp.
#pragma once

#include <optional>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/scalar.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple {

/// The eight rates at the configuration q (Phi(q) = 0) from the three chosen ones: lean,
/// steer and rear-wheel rates (phi_dot, delta_dot, theta_R_dot). G(q) u = 0 (section 3(c))
/// solved for the other five (x_P, y_P, psi, theta_B, theta_F rates); std::nullopt where the
/// three do not determine them (the front wheel crosswise to the line between the contacts).
template <class T>
std::optional<Vector8<T>> rates_on_the_constraints(const WhippleModel& model, const Vector8<T>& q, const T& phi_dot,
                                                   const T& delta_dot, const T& theta_R_dot);

template <class T>
struct ConstrainedAccelerations {
  Vector8<T> u_dot;            ///< the eight accelerations
  ConstraintVector<T> lambda;  ///< multipliers, ordered like G's rows [N]
};

/// The solve at a tree state with its dynamics terms; std::nullopt where the matrix is
/// singular: G rank deficient, or M singular on the constraints' null space.
template <class T>
std::optional<ConstrainedAccelerations<T>> constrained_accelerations(const WhippleModel& model,
                                                                     const TreeState<T>& state,
                                                                     const DynamicsTerms<T>& d);

/// The accelerations u' = N u_I' + a_0 by Kane's equations for the allowed motions of a rate
/// split, (N^T M N) u_I' = N^T (f - M a_0) with a_0 from the constraint bias G_dot u
/// (dynamics.hpp, kane_terms): a 3 x 3 solve, all the explicit integrator's right-hand side
/// needs; std::nullopt where the split's block of G is singular or N^T M N is not numerically
/// positive definite.
std::optional<Vector8<double>> kane_accelerations(const WhippleModel& model, const TreeState<double>& state,
                                                  const AllowedMotions& motions, const GeneralizedInputs<double>& tau);

/// A state on the constraints with what the dynamics of a rate split need of it, evaluated
/// once for all who use it (the right-hand side, the events and the samples).
struct StateOnConstraints {
  Vector8<double> q;       ///< the eight coordinates, Phi(q) = 0
  Vector8<double> u;       ///< the eight rates, G u = 0
  TreeState<double> tree;  ///< kinematics at (q, u), the motion included
  ConstraintJacobian<double> G;
  AllowedMotions motions;  ///< of the split: u = N u_I
};

/// The state (q, u) with the allowed motions of `partition`.
StateOnConstraints state_on_constraints(const WhippleModel& model, const Vector8<double>& q, const Vector8<double>& u,
                                        const SpeedPartition& partition);

/// The state on the constraints with q's coordinates but theta_B and with the independent
/// rates u_I of `partition`: theta_B from Phi(q) = 0 by Newton's method started at q's
/// (solve_pitch_from), the other rates from G u = 0, u = N u_I. These are the unknowns of the
/// explicit path's ODE, and the ones IDA's interpolant is accurate in at its samples
/// (docs/nonlinear-model.md). Into `s` in place, which is a few kilobytes.
/// @throws NoConfigurationError where no pitch puts the front wheel on the ground or the
///   split's block of G is singular
void state_from_independent(const WhippleModel& model, const Vector8<double>& q, const Eigen::Vector3d& u_I,
                            const SpeedPartition& partition, StateOnConstraints& s);

/// The multipliers of the accelerations u' at a state: G^T lambda = M u' - f on the
/// dependent rows of the state's split, G_D^T lambda = (M u' - f)_D, with M u' - f by the
/// tree's backward recursion (generalized_residual, dynamics.hpp) and the LU of G_D the
/// allowed motions hold. u' must satisfy Kane's equations of some split (N^T (M u' - f) = 0,
/// as kane_accelerations' do): then the other rows hold too and lambda is exact to rounding;
/// for any other u' it is not the least-squares fit. std::nullopt where the split's block
/// of G is singular.
std::optional<ConstraintVector<double>> constraint_multipliers(const WhippleModel& model, const StateOnConstraints& s,
                                                               const Vector8<double>& u_dot,
                                                               const GeneralizedInputs<double>& tau);

/// The same accelerations and multipliers by Kane's equations for the state's rate split
/// (kane_accelerations above), then constraint_multipliers. Three and five unknowns instead
/// of thirteen: cheaper, for the samples and the lift-off events that the integrators
/// evaluate at every step. Agrees with the solve above to rounding (test_nonlinear_eom);
/// std::nullopt where the split's block of G is singular or N^T M N is not numerically
/// positive definite.
std::optional<ConstrainedAccelerations<double>> constrained_accelerations(const WhippleModel& model,
                                                                          const StateOnConstraints& s,
                                                                          const GeneralizedInputs<double>& tau);

#define WHIPPLE_CONSTRAINED_ACCELERATIONS_INSTANTIATIONS(prefix, T)                                                    \
  prefix template std::optional<Vector8<T>> rates_on_the_constraints(const WhippleModel&, const Vector8<T>&, const T&, \
                                                                     const T&, const T&);                              \
  prefix template std::optional<ConstrainedAccelerations<T>> constrained_accelerations(                                \
      const WhippleModel&, const TreeState<T>&, const DynamicsTerms<T>&);
WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_CONSTRAINED_ACCELERATIONS_INSTANTIATIONS, extern)

}  // namespace whipple
