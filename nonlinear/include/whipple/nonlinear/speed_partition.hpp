// The split of the eight rates u into three independent and five dependent ones that the
// index-1 DAE (dae_residual.hpp) projects the Newton-Euler equations with. No fixed split
// is regular everywhere the bicycle can go: with (phi, delta, theta_R) independent, the
// block of the other five is singular where the front wheel turns crosswise to the line
// between the contacts. The split is therefore picked by column pivoting of G (the picks of
// a column-pivoted QR) and re-picked as the motion goes (docs/nonlinear-model.md).
#pragma once

#include <array>

#include <Eigen/Core>

#include "whipple/nonlinear/contact.hpp"

namespace whipple {

struct SpeedPartition {
  std::array<int, 3> independent;  ///< by Coordinate, ascending
  std::array<int, 5> dependent;    ///< by Coordinate, ascending; G's columns here are regular
};

/// Whether theta_B's rate must be dependent: the explicit integrator solves the pitch from
/// the holonomic constraint (Phi_theta_B != 0 wherever it can), so its rate follows too.
enum class PitchRate { free, dependent };

/// The dependent rates as the five columns column pivoting of G picks first (the picks of a
/// column-pivoted QR), i.e. greedily the best conditioned 5 x 5 block (with theta_B's column taken first
/// for PitchRate::dependent).
SpeedPartition best_partition(const ConstraintJacobian<double>& G, PitchRate pitch_rate = PitchRate::free);

/// The 2-norm condition number of G's dependent block (infinity where it is singular).
double partition_condition(const ConstraintJacobian<double>& G, const SpeedPartition& partition);

/// Keeps `partition` while its block's condition is within `kRepartitionFactor` of that of
/// best_partition(G, pitch_rate), else replaces it by the latter: the hysteresis keeps the
/// split from flickering between two about equally good ones. @return whether it was replaced.
inline constexpr double kRepartitionFactor = 10.0;
bool update_partition(const ConstraintJacobian<double>& G, SpeedPartition& partition,
                      PitchRate pitch_rate = PitchRate::free);

/// The motions the velocity constraints allow at a configuration, for a rate split: G's
/// block of dependent columns G_D factored once (LU with partial pivoting), then
///   N   (8 x 3; column k: independent rate k at 1, the others 0; G N = 0), so u = N u_I,
///   a_0 (the accelerations at u_I' = 0 that satisfy G u' + G_dot u = 0: (0; -G_D^-1 G_dot u)),
/// so that every u' on the constraints is N u_I' + a_0.
class AllowedMotions {
 public:
  /// None: regular() is false until one is assigned.
  AllowedMotions() = default;
  AllowedMotions(const ConstraintJacobian<double>& G, const SpeedPartition& partition) { factor(G, partition); }
  /// The motions of G and `partition` in place of these (no copy of the factors: the explicit
  /// path's right-hand side factors at every evaluation into the state it keeps).
  void factor(const ConstraintJacobian<double>& G, const SpeedPartition& partition);
  /// Whether G_D is regular (no zero pivot); N and a_0 are NaN otherwise.
  bool regular() const { return regular_; }
  const SpeedPartition& partition() const { return partition_; }
  const Eigen::Matrix<double, kCoordinateCount, 3>& N() const { return N_; }
  Vector8<double> a_0(const ConstraintVector<double>& bias) const;
  /// x with G_D^T x = b: the multipliers lambda from the dependent rows r_D of
  /// G^T lambda = r (with r in the range of G^T, its other rows follow).
  ConstraintVector<double> solve_transposed(const ConstraintVector<double>& b) const;

 private:
  /// x with G_D x = b.
  Eigen::Matrix<double, 5, 1> solve(Eigen::Matrix<double, 5, 1> b) const;

  SpeedPartition partition_{};
  Eigen::Matrix<double, 5, 5, Eigen::RowMajor> lu_;  ///< L (unit, below the diagonal) and U of P G_D
  std::array<int, 5> pivot_{};                       ///< row swapped into row k at step k
  bool regular_ = false;
  Eigen::Matrix<double, kCoordinateCount, 3> N_;
};

}  // namespace whipple
