#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "eigenvalue_order.hpp"
#include "turn_jacobian.hpp"
#include "whipple/common/check.hpp"
#include "whipple/turns/steady_turn.hpp"

namespace whipple {
namespace {

/// The columns of the steady-motion Jacobian (kSteadyMotionVariables) for the
/// coordinates and the wheel rate.
constexpr int kPhiColumn = 0, kDeltaColumn = 1, kThetaRDotColumn = 4;

/// The tangent of the family of turns at the same steer torque: the turns are the zeros of
/// (phi'', delta'', theta_R'') in (phi, delta, dtheta_R/dt) at phi_dot = delta_dot = 0, a
/// curve, so the tangent is the null vector of that 3 x 3 block of the Jacobian (rank 2 on a
/// regular point of the family).
Eigen::Matrix<double, 5, 1> family_tangent(const Eigen::Matrix<double, 3, 6>& J) {
  Eigen::Matrix3d E;
  E << J.col(kPhiColumn), J.col(kDeltaColumn), J.col(kThetaRDotColumn);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(E, Eigen::ComputeFullV);
  const Eigen::Vector3d n = svd.matrixV().col(2);
  Eigen::Matrix<double, 5, 1> t;
  t << n[0], n[1], 0.0, 0.0, n[2];
  return t;
}

}  // namespace

Eigen::Matrix<double, 3, 6> turn_jacobian(const WhippleModel& model, const SteadyTurn& turn,
                                          DifferentiationMethod method) {
  OperatingPoint point;
  point.coordinates[kEomPhi] = turn.phi;
  point.coordinates[kEomDelta] = turn.delta;
  point.speeds = EomSpeeds<double>(0.0, 0.0, turn.theta_R_dot);
  point.inputs.T_delta = turn.T_delta;
  return steady_motion_jacobian(model, point, method);
}

Eigen::Matrix<double, 5, 5> torque_held_matrix(const Eigen::Matrix<double, 3, 6>& J) {
  Eigen::Matrix<double, 5, 5> A = Eigen::Matrix<double, 5, 5>::Zero();
  A(0, 2) = 1.0;                        // d phi / dt = phi_dot
  A(1, 3) = 1.0;                        // d delta / dt = delta_dot
  A.bottomRows<3>() = J.leftCols<5>();  // the state's columns, in its order
  return A;
}

TurnStability turn_stability(const WhippleModel& model, const SteadyTurn& turn, DifferentiationMethod method) {
  const Eigen::Matrix<double, 3, 6> J = turn_jacobian(model, turn, method);

  TurnStability s;
  s.A = torque_held_matrix(J);

  const Eigen::EigenSolver<Eigen::Matrix<double, 5, 5>> eigen(s.A, true);
  WHIPPLE_THROW_UNLESS(eigen.info() == Eigen::Success,
                       "the eigenvalues of the linearization about the turn did not converge");
  const Eigen::Matrix<double, 5, 1> t = family_tangent(J);
  const Eigen::Matrix<std::complex<double>, 5, 5> vectors = eigen.eigenvectors();  // computed on each call
  int family = 0;
  for (int i = 0; i < 5; ++i) {
    const auto v = vectors.col(i);
    const double alignment = std::abs(v.dot(t.cast<std::complex<double>>())) / (v.norm() * t.norm());
    if (alignment > s.family_alignment) s.family_alignment = alignment, family = i;
  }
  s.family_eigenvalue = eigen.eigenvalues()[family];
  int k = 0;
  for (int i = 0; i < 5; ++i) {
    if (i != family) s.eigenvalues[k++] = eigen.eigenvalues()[i];
  }
  sort_eigenvalues(s.eigenvalues);
  s.stable = all_decay(s.eigenvalues);
  return s;
}

}  // namespace whipple
