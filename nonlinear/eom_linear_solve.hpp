// Dense linear solves for the equations of motion, for double and forward-mode Jets: a Jet
// system is factorized once in double and its derivatives follow from differentiating
// A x = b, i.e. A dx = db - dA x (exact for first-order Jets, and cheaper and safer than
// pivoting on Jet values inside Eigen's LU).
#pragma once

#include <optional>

#include <ceres/jet.h>
#include <Eigen/Core>
#include <Eigen/LU>

namespace whipple::detail {

/// x with A x = b, or std::nullopt if A is numerically singular (full-pivot LU rank).
template <int N, int K>
std::optional<Eigen::Matrix<double, N, K>> solve_dense(const Eigen::Matrix<double, N, N>& A,
                                                       const Eigen::Matrix<double, N, K>& b) {
  const Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(A);
  if (lu.rank() < N) return std::nullopt;
  return Eigen::Matrix<double, N, K>(lu.solve(b));
}

template <int N, int D>
std::optional<Eigen::Matrix<ceres::Jet<double, D>, N, 1>> solve_dense(
    const Eigen::Matrix<ceres::Jet<double, D>, N, N>& A, const Eigen::Matrix<ceres::Jet<double, D>, N, 1>& b) {
  using Jet = ceres::Jet<double, D>;
  const Eigen::Matrix<double, N, N> A0 = A.unaryExpr([](const Jet& x) { return x.a; });
  const Eigen::FullPivLU<Eigen::Matrix<double, N, N>> lu(A0);
  if (lu.rank() < N) return std::nullopt;
  Eigen::Matrix<double, N, 1> x0 = lu.solve(b.unaryExpr([](const Jet& x) { return x.a; }));
  Eigen::Matrix<double, N, D> rhs;  // column k: db_k - dA_k x0
  for (int i = 0; i < N; ++i) {
    rhs.row(i) = b[i].v.transpose();
    for (int j = 0; j < N; ++j) rhs.row(i) -= x0[j] * A(i, j).v.transpose();
  }
  const Eigen::Matrix<double, N, D> dx = lu.solve(rhs);
  Eigen::Matrix<Jet, N, 1> x;
  for (int i = 0; i < N; ++i) x[i] = Jet(x0[i], dx.row(i).transpose());
  return x;
}

}  // namespace whipple::detail
