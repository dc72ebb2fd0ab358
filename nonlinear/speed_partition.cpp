#include "whipple/nonlinear/speed_partition.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace whipple {

SpeedPartition best_partition(const ConstraintJacobian<double>& G) {
  const Eigen::ColPivHouseholderQR<ConstraintJacobian<double>> qr(G);
  const auto& permutation = qr.colsPermutation().indices();
  SpeedPartition partition{};
  std::array<bool, kCoordinateCount> is_dependent{};
  for (int k = 0; k < kConstraintCount; ++k) is_dependent[permutation[k]] = true;
  int d = 0, i = 0;
  for (int c = 0; c < kCoordinateCount; ++c) {
    if (is_dependent[c]) partition.dependent[d++] = c;
    else partition.independent[i++] = c;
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

bool update_partition(const ConstraintJacobian<double>& G, SpeedPartition& partition) {
  const SpeedPartition best = best_partition(G);
  if (best.dependent == partition.dependent) return false;
  if (partition_condition(G, partition) <= kRepartitionFactor * partition_condition(G, best)) return false;
  partition = best;
  return true;
}

template <class T>
AllowedMotions<T> allowed_motions(const ConstraintJacobian<T>& G, const ConstraintVector<T>& bias,
                                  const SpeedPartition& partition) {
  Eigen::Matrix<T, 5, 5> G_D;
  Eigen::Matrix<T, 5, 4> rhs;  // [G_I, G_dot u]
  for (int j = 0; j < 5; ++j) G_D.col(j) = G.col(partition.dependent[j]);
  for (int j = 0; j < 3; ++j) rhs.col(j) = G.col(partition.independent[j]);
  rhs.col(3) = bias;
  const Eigen::Matrix<T, 5, 4> solved = -G_D.partialPivLu().solve(rhs);
  AllowedMotions<T> motions;
  motions.N.setZero();
  motions.a_0.setZero();
  for (int j = 0; j < 3; ++j) motions.N(partition.independent[j], j) = T(1.0);
  for (int i = 0; i < 5; ++i) {
    motions.N.row(partition.dependent[i]) = solved.row(i).template head<3>();
    motions.a_0[partition.dependent[i]] = solved(i, 3);
  }
  return motions;
}

template AllowedMotions<double> allowed_motions(const ConstraintJacobian<double>&,
                                                const ConstraintVector<double>&,
                                                const SpeedPartition&);

}  // namespace whipple
