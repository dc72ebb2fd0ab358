#include "whipple/nonlinear/speed_partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/SVD>

namespace whipple {

namespace {

/// A's columns in the order column pivoting puts them, the first kConstraintCount picked as a
/// column-pivoted QR (Golub and Van Loan, Matrix Computations, 4th ed., section 5.4.2): each
/// the one of largest norm after the columns picked before are projected out; `first`, if not
/// negative, is picked first whatever its norm. The norms are computed afresh after each
/// projection (modified Gram-Schmidt) where Householder QR downdates them, and the columns are
/// searched in the order the swaps leave them, as Eigen's ColPivHouseholderQR does, so that an
/// exact tie at the first pick resolves alike (later near ties may break differently: Eigen's
/// downdated norms carry rounding of about the square root of the machine epsilon, relative).
/// Written out for the fixed 5 x 8 size and without forming Q or R, it costs a fraction of
/// Eigen's ColPivHouseholderQR.
std::array<int, kCoordinateCount> pivot_columns(ConstraintJacobian<double> A, int first) {
  std::array<int, kCoordinateCount> order;
  for (int c = 0; c < kCoordinateCount; ++c) order[c] = c;
  for (int k = 0; k < kConstraintCount; ++k) {
    const bool forced = k == 0 && first >= 0;
    int pick = forced ? first : k;
    double largest = A.col(order[pick]).squaredNorm();
    for (int j = k + 1; j < kCoordinateCount && !forced; ++j) {
      const double norm = A.col(order[j]).squaredNorm();
      if (norm > largest) largest = norm, pick = j;
    }
    std::swap(order[k], order[pick]);
    if (largest == 0.0) continue;  // nothing to project out
    const Eigen::Matrix<double, kConstraintCount, 1> e = A.col(order[k]) / std::sqrt(largest);
    for (int j = k + 1; j < kCoordinateCount; ++j) A.col(order[j]) -= e * e.dot(A.col(order[j]));
  }
  return order;
}

}  // namespace

SpeedPartition best_partition(const ConstraintJacobian<double>& G, PitchRate pitch_rate) {
  const std::array<int, kCoordinateCount> order = pivot_columns(G, pitch_rate == PitchRate::dependent ? kThetaB : -1);
  std::array<bool, kCoordinateCount> is_dependent{};
  for (int k = 0; k < kConstraintCount; ++k) is_dependent[order[k]] = true;
  SpeedPartition partition{};
  int d = 0, i = 0;
  for (int c = 0; c < kCoordinateCount; ++c) {
    if (is_dependent[c])
      partition.dependent[d++] = c;
    else
      partition.independent[i++] = c;
  }
  return partition;
}

double partition_condition(const ConstraintJacobian<double>& G, const SpeedPartition& partition) {
  // Dynamic size: g++ 12 warns of an uninitialized read inside Eigen's fixed-size JacobiSVD.
  Eigen::MatrixXd block(5, 5);
  for (int j = 0; j < 5; ++j) block.col(j) = G.col(partition.dependent[j]);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(block);
  const double smallest = svd.singularValues()[4];
  return smallest > 0.0 ? svd.singularValues()[0] / smallest : std::numeric_limits<double>::infinity();
}

bool update_partition(const ConstraintJacobian<double>& G, SpeedPartition& partition, PitchRate pitch_rate) {
  const SpeedPartition best = best_partition(G, pitch_rate);
  if (best.dependent == partition.dependent) return false;
  if (partition_condition(G, partition) <= kRepartitionFactor * partition_condition(G, best)) return false;
  partition = best;
  return true;
}

namespace {

/// Whether the split's first two dependent rates are x_P' and y_P' with G's columns of them
/// as contact.hpp builds them: (0, 1, 0, 1, 0) and (0, 0, 1, 0, 1), the translations moving
/// both contact points alike and neither's height. Then the rear contact's rows 1 and 2 give
/// x_P' and y_P' from the other rates (section 3(c)), and the elimination's first two steps
/// are known.
bool rear_rows_explicit(const ConstraintJacobian<double>& G, const SpeedPartition& partition) {
  if (partition.dependent[0] != kXP || partition.dependent[1] != kYP) return false;
  for (int i = 0; i < kConstraintCount; ++i) {
    if (G(i, kXP) != (i == 1 || i == 3 ? 1.0 : 0.0)) return false;
    if (G(i, kYP) != (i == 2 || i == 4 ? 1.0 : 0.0)) return false;
  }
  return true;
}

using EliminationRows = Eigen::Matrix<double, 5, 8, Eigen::RowMajor>;

/// Steps First to 4 of the elimination with partial pivoting of A's left 5 x 5 block,
/// carried along its other columns; pivot[k] is the row swapped into row k at step k.
/// @return false at a zero pivot (A then half eliminated).
template <int First>
bool eliminate_pivoted(EliminationRows& A, std::array<int, 5>& pivot) {
#pragma GCC unroll 5
  for (int k = First; k < 5; ++k) {
    int p = k;
    for (int i = k + 1; i < 5; ++i)
      if (std::abs(A(i, k)) > std::abs(A(p, k))) p = i;
    pivot[k] = p;
    if (A(p, k) == 0.0) return false;
    if (p != k) A.row(k).swap(A.row(p));
#pragma GCC unroll 4
    for (int i = k + 1; i < 5; ++i) {
      A(i, k) /= A(k, k);
#pragma GCC unroll 7
      for (int j = k + 1; j < 8; ++j) A(i, j) -= A(i, k) * A(k, j);
    }
  }
  return true;
}

}  // namespace

void AllowedMotions::factor(const ConstraintJacobian<double>& G, const SpeedPartition& partition) {
  partition_ = partition;
  regular_ = true;
  // Gaussian elimination with partial pivoting, written out for the fixed 5 x 5 block and
  // carried along the three columns -G_I of the independent rates, so that N's dependent
  // rows need only the back substitution: the explicit integrator factors it at every
  // evaluation, and Eigen's PartialPivLU takes the general blocked path at this size, several
  // times the work. Rows are contiguous for the swaps.
  EliminationRows A;  // [G_D | -G_I]
  for (int j = 0; j < 5; ++j) A.col(j) = G.col(partition.dependent[j]);
  for (int j = 0; j < 3; ++j) A.col(5 + j) = -G.col(partition.independent[j]);
  bool pivots_nonzero = false;
  if (rear_rows_explicit(G, partition)) {
    // The first two steps in closed form, as partial pivoting takes them: x_P's column pivots
    // on row 1 (rear x) and y_P's on row 2 (rear y), the first of the largest entries; their
    // multipliers are 1 on the front contact's rows 3 and 4 and 0 on the others, which the
    // swaps leave in place. Only the front rows change, front x less rear x and front y less
    // rear y, and the pivoted steps are left the front contact's 3 x 3 block.
    A.row(0).swap(A.row(1));
    A.row(1).swap(A.row(2));  // rear x, rear y, front z, front x, front y
    pivot_[0] = 1;
    pivot_[1] = 2;
#pragma GCC unroll 6
    for (int j = 2; j < 8; ++j) {
      A(3, j) -= A(0, j);
      A(4, j) -= A(1, j);
    }
    pivots_nonzero = eliminate_pivoted<2>(A, pivot_);
  } else {
    pivots_nonzero = eliminate_pivoted<0>(A, pivot_);
  }
  if (!pivots_nonzero) {  // N and a_0 NaN, never a plausible number
    regular_ = false;
    lu_.setConstant(std::numeric_limits<double>::quiet_NaN());
    N_.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  lu_ = A.leftCols<5>();
  // U X = (L^-1 P)(-G_I): the dependent rows of N.
#pragma GCC unroll 5
  for (int k = 4; k >= 0; --k) {
#pragma GCC unroll 3
    for (int c = 5; c < 8; ++c) {
#pragma GCC unroll 4
      for (int j = k + 1; j < 5; ++j) A(k, c) -= A(k, j) * A(j, c);
      A(k, c) /= A(k, k);
    }
  }
  N_.setZero();
  for (int j = 0; j < 3; ++j) {
    N_(partition.independent[j], j) = 1.0;
    for (int i = 0; i < 5; ++i) N_(partition.dependent[i], j) = A(i, 5 + j);
  }
}

Eigen::Matrix<double, 5, 1> AllowedMotions::solve(Eigen::Matrix<double, 5, 1> b) const {
  // The row swaps first (L's rows were swapped with them), then L y = P b and U x = y.
  // Unrolled: a_0 solves it at every evaluation of the explicit path's right-hand side.
#pragma GCC unroll 5
  for (int k = 0; k < 5; ++k) std::swap(b[k], b[pivot_[k]]);
#pragma GCC unroll 5
  for (int k = 0; k < 5; ++k)
#pragma GCC unroll 4
    for (int i = k + 1; i < 5; ++i) b[i] -= lu_(i, k) * b[k];
#pragma GCC unroll 5
  for (int k = 4; k >= 0; --k) {
#pragma GCC unroll 4
    for (int j = k + 1; j < 5; ++j) b[k] -= lu_(k, j) * b[j];
    b[k] /= lu_(k, k);
  }
  return b;
}

ConstraintVector<double> AllowedMotions::solve_transposed(const ConstraintVector<double>& b) const {
  // P G_D = L U, so G_D^T = U^T L^T P: U^T y = b, L^T z = y, x = P^T z (the swaps undone
  // in reverse order).
  ConstraintVector<double> x = b;
  for (int k = 0; k < 5; ++k) {
    for (int j = 0; j < k; ++j) x[k] -= lu_(j, k) * x[j];
    x[k] /= lu_(k, k);
  }
  for (int k = 4; k >= 0; --k)
    for (int i = k + 1; i < 5; ++i) x[k] -= lu_(i, k) * x[i];
  for (int k = 4; k >= 0; --k) std::swap(x[k], x[pivot_[k]]);
  return x;
}

Vector8<double> AllowedMotions::a_0(const ConstraintVector<double>& bias) const {
  Vector8<double> a = Vector8<double>::Zero();
  const Eigen::Matrix<double, 5, 1> dependent = solve(-bias);
  for (int i = 0; i < 5; ++i) a[partition_.dependent[i]] = dependent[i];
  return a;
}

}  // namespace whipple
