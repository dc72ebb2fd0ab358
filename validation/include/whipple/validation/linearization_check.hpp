// The cross-check: the numerical linearization of the nonlinear model
// (whipple/nonlinear/linearization_fit.hpp) against the analytic matrices of Appendix A
// (whipple::linear), entry by entry and eigenvalue by eigenvalue, in digits (error_digits of
// report.hpp) of |numerical - analytic| / |analytic|, or of |numerical| where the analytic
// entry is 0 (absolute, in the entry's SI unit).
#pragma once

#include <array>
#include <complex>
#include <span>

#include <Eigen/Core>

#include "whipple/core/parameters.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/nonlinear/linearization_fit.hpp"
#include "whipple/validation/report.hpp"

namespace whipple::validation {

/// Agreeing digits of one number (see the file comment).
double agreeing_digits(double numerical, double analytic);

/// The smallest agreeing digits over the four entries.
double matrix_digits(const Eigen::Matrix2d& numerical, const Eigen::Matrix2d& analytic);

/// The smallest agreeing digits over the eigenvalues of the numerical A and the
/// reference eigenvalues, paired by the assignment of least total distance. Relative to
/// max(|lambda|, 1/s): an eigenvalue's round-off is of the order of eps |A|, not of
/// eps |lambda|, so a root near 0 (the capsize root near v_c: -0.004 1/s at 6 m/s) has no
/// more significant digits than the paper prints decimals (the convention of report.hpp).
double eigenvalue_digits(const Eigen::Matrix4d& A, const std::array<std::complex<double>, 4>& reference);

/// The eigenvalues of the numerical A, in the order that best matches `reference`.
/// @throws ComputationError where they cannot be computed (an entry of A not finite).
std::array<std::complex<double>, 4> matched_eigenvalues(const Eigen::Matrix4d& A,
                                                        const std::array<std::complex<double>, 4>& reference);

/// The smallest agreeing digits of each compared quantity.
struct LinearizationDigits {
  double M{}, C1{}, K0{}, K2{};
  double eigenvalues{};  ///< over every speed of the linearization

  /// The smallest of the five.
  double min() const;
};

/// The numerical linearization (its fit, and the eigenvalues of its A at each speed and
/// gravity g) against `analytic`.
LinearizationDigits compare_with_analytic(const NumericalLinearization& numerical, const LinearModel& analytic,
                                          double g);

/// Both sides from the same parameters.
struct LinearizationCheck {
  LinearModel analytic;
  NumericalLinearization numerical;
  LinearizationDigits digits;
};

/// Linearizes the nonlinear model of `p` at `speeds` by `method` and compares it with
/// linear_model(p).
/// @throws as numerical_linearization and linear_model do
LinearizationCheck check_linearization(const BicycleParameters& p, std::span<const double> speeds,
                                       DifferentiationMethod method);

}  // namespace whipple::validation
