// Eigenvalues, eigenvectors and modes of the linearized model (5.3) at any forward speed,
// and over a sweep of speeds with the eigenvalues tracked continuously.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "whipple/linear/linear_model.hpp"
#include "whipple/linear/mode.hpp"

namespace whipple {

/// One eigenvalue lambda of the state matrix A(v, g) with its eigenvector and mode.
struct Eigenpair {
  std::complex<double> value;  ///< eigenvalue lambda [1/s]
  Eigen::Vector4cd vector;     ///< eigenvector for x = (phi, delta, phi', delta'): unit
                               ///< 2-norm, largest-magnitude component real and positive
  Mode mode{};                 ///< the mode lambda belongs to (see Mode)
};

/// The four eigenpairs at one speed, in a fixed slot order that follows each root
/// continuously in v (each slot is one branch of the root locus between merges):
///   v >= 0: slot 0, 1 the weave pair (Im > 0 first); below v_d the two falling pendulum
///           roots that merge into it (the capsize pair's, then the castering pair's);
///           slot 2 capsize, slot 3 castering.
///   v < 0:  the mirror image (v, lambda) -> (-v, -lambda): slot k holds minus the root of
///           slot k+2 (mod 4) at |v|, same mode, so that the weave is in slots 2, 3 (Im < 0
///           first) and each slot stays continuous through v = 0.
/// (-0.0 counts as negative: both orders agree at v = 0.)
struct EigenAnalysis {
  double v{};                      ///< forward speed [m/s]
  std::array<Eigenpair, 4> pairs;  ///< the eigenpairs in slot order
};

/// The eigenvalues of a real 4 x 4 matrix from Eigen's real Schur form (EigenSolver), a
/// conjugate pair in neighbouring entries; nullopt where the iteration does not converge (a
/// matrix with a NaN or infinite entry). The one instantiation of the solver, which is among
/// the slowest templates to compile, for every 4 x 4 state matrix whipple analyses.
std::optional<Eigen::Vector4cd> eigenvalues_4x4(const Eigen::Matrix4d& A);

/// A = V diag(lambda) V^-1, from the same solver.
struct EigenDecomposition4x4 {
  Eigen::Vector4cd lambda;  ///< the eigenvalues, as eigenvalues_4x4 orders them
  Eigen::Matrix4cd V;       ///< the eigenvectors, column k for lambda[k] (unit length)
  Eigen::Matrix4cd V_inverse;
};

/// The eigen-decomposition of a real 4 x 4 matrix; nullopt where the iteration does not
/// converge or the eigenvectors are not independent (a defective matrix: V singular to
/// rounding, its reciprocal condition number below 1e-12).
std::optional<EigenDecomposition4x4> eigen_decomposition_4x4(const Eigen::Matrix4d& A);

/// Eigen-analysis of A(v, g) (state_matrix) at one speed: eigenvalues from Eigen's real
/// Schur form of the fixed-size 4x4 matrix, each polished by a Newton step on (6.5);
/// eigenvectors from the null space of M lambda^2 + v C1 lambda + g K0 + v^2 K2.
/// @throws ComputationError if the eigenvalue solver does not converge (e.g. on a model, v
///   or g that is not finite).
EigenAnalysis eigen_analysis(const LinearModel& model, double v, double g);

/// Eigen-analysis at each of `speeds` (any order, any sign), with the slots tracked from
/// one speed to the next: the eigenvalues of neighbouring speeds are matched by the
/// assignment of least total squared distance, halving the step (down to 1e-9 |v|-scale)
/// wherever that assignment is not the slot order or roots are closer than they move.
/// Where the tracked order and the single-speed order disagree the tracked one is kept
/// (the tests check that for the bicycles in data/ they never disagree).
/// @throws ComputationError as eigen_analysis.
std::vector<EigenAnalysis> eigen_sweep(const LinearModel& model, std::span<const double> speeds, double g);

}  // namespace whipple
