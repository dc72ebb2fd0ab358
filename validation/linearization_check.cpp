#include "whipple/validation/linearization_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "whipple/common/check.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple::validation {

double agreeing_digits(double numerical, double analytic) {
  const double error = std::abs(numerical - analytic);
  return error_digits(analytic == 0.0 ? error : error / std::abs(analytic));
}

double matrix_digits(const Eigen::Matrix2d& numerical, const Eigen::Matrix2d& analytic) {
  double digits = kExactDigits;
  for (int k = 0; k < 4; ++k) digits = std::min(digits, agreeing_digits(numerical.data()[k], analytic.data()[k]));
  return digits;
}

std::array<std::complex<double>, 4> matched_eigenvalues(const Eigen::Matrix4d& A,
                                                        const std::array<std::complex<double>, 4>& reference) {
  const std::optional<Eigen::Vector4cd> found = eigenvalues_4x4(A);
  // A numerical linearization with a NaN or infinite entry.
  WHIPPLE_THROW_UNLESS(found.has_value(),
                       "linearization check: Eigen's EigenSolver did not converge on the numerical state matrix "
                       "(is every entry finite?)");
  const Eigen::Vector4cd& values = *found;
  std::array<int, 4> order = {0, 1, 2, 3}, best = order;
  double best_distance = std::numeric_limits<double>::infinity();
  do {  // 24 assignments: try them all
    double distance = 0.0;
    for (int k = 0; k < 4; ++k) distance += std::abs(values[order[k]] - reference[k]);
    if (distance < best_distance) {
      best_distance = distance;
      best = order;
    }
  } while (std::next_permutation(order.begin(), order.end()));
  std::array<std::complex<double>, 4> matched;
  for (int k = 0; k < 4; ++k) matched[k] = values[best[k]];
  return matched;
}

double eigenvalue_digits(const Eigen::Matrix4d& A, const std::array<std::complex<double>, 4>& reference) {
  const std::array<std::complex<double>, 4> matched = matched_eigenvalues(A, reference);
  double digits = kExactDigits;
  for (int k = 0; k < 4; ++k) {
    digits =
        std::min(digits, error_digits(std::abs(matched[k] - reference[k]) / std::max(std::abs(reference[k]), 1.0)));
  }
  return digits;
}

double LinearizationDigits::min() const { return std::min({M, C1, K0, K2, eigenvalues}); }

LinearizationDigits compare_with_analytic(const NumericalLinearization& numerical, const LinearModel& analytic,
                                          double g) {
  LinearizationDigits digits;
  digits.M = matrix_digits(numerical.fit.M, analytic.M);
  digits.C1 = matrix_digits(numerical.fit.C1, analytic.C1);
  digits.K0 = matrix_digits(numerical.fit.K0, analytic.K0);
  digits.K2 = matrix_digits(numerical.fit.K2, analytic.K2);
  digits.eigenvalues = kExactDigits;
  for (std::size_t i = 0; i < numerical.speeds.size(); ++i) {
    const EigenAnalysis analysis = eigen_analysis(analytic, numerical.speeds[i], g);
    std::array<std::complex<double>, 4> reference;
    for (int k = 0; k < 4; ++k) reference[k] = analysis.pairs[k].value;
    digits.eigenvalues = std::min(digits.eigenvalues, eigenvalue_digits(numerical.state_spaces[i].A, reference));
  }
  return digits;
}

LinearizationCheck check_linearization(const BicycleParameters& p, std::span<const double> speeds,
                                       DifferentiationMethod method) {
  LinearizationCheck check{linear_model(p), numerical_linearization(p, speeds, method), {}};
  check.digits = compare_with_analytic(check.numerical, check.analytic, p.g);
  return check;
}

}  // namespace whipple::validation
