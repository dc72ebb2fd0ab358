// The split of the eight rates u into three independent and five dependent ones that the
// index-1 DAE (dae_residual.hpp) projects the Newton-Euler equations with. No fixed split
// is regular everywhere the bicycle can go: with (phi, delta, theta_R) independent, the
// block of the other five is singular where the front wheel turns crosswise to the line
// between the contacts. The split is therefore picked from a column-pivoted QR
// factorization of G and re-picked as the motion goes (docs/nonlinear-model.md).
#pragma once

#include <array>

#include <Eigen/Core>

#include "whipple/nonlinear/contact.hpp"

namespace whipple {

struct SpeedPartition {
  std::array<int, 3> independent;  ///< by Coordinate, ascending
  std::array<int, 5> dependent;    ///< by Coordinate, ascending; G's columns here are regular
};

/// The dependent rates as the five columns a column-pivoted Householder QR of G picks
/// first, i.e. greedily the best conditioned 5 x 5 block.
SpeedPartition best_partition(const ConstraintJacobian<double>& G);

/// The 2-norm condition number of G's dependent block (infinity where it is singular).
double partition_condition(const ConstraintJacobian<double>& G, const SpeedPartition& partition);

/// Keeps `partition` while its block's condition is within `kRepartitionFactor` of that of
/// best_partition(G), else replaces it by the latter: the hysteresis keeps the split from
/// flickering between two about equally good ones. @return whether it was replaced.
inline constexpr double kRepartitionFactor = 10.0;
bool update_partition(const ConstraintJacobian<double>& G, SpeedPartition& partition);

/// The motions the velocity constraints allow at a state, for a rate split.
template <class T>
struct AllowedMotions {
  Eigen::Matrix<T, kCoordinateCount, 3> N;  ///< column k: independent rate k at 1, the others 0; G N = 0
  Vector8<T> a_0;  ///< accelerations at u_I' = 0 that satisfy G u' + G_dot u = 0: (0; -G_D^-1 G_dot u)
};

template <class T>
AllowedMotions<T> allowed_motions(const ConstraintJacobian<T>& G, const ConstraintVector<T>& bias,
                                  const SpeedPartition& partition);

// In double only, as the simulation that uses it (speed_partition.cpp).
extern template AllowedMotions<double> allowed_motions(const ConstraintJacobian<double>&,
                                                       const ConstraintVector<double>&,
                                                       const SpeedPartition&);

}  // namespace whipple
