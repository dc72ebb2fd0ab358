// Shared by the linearization tests: the required thresholds and the check of one
// numerical linearization against Appendix A.
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <string_view>

#include "whipple/validation/linearization_check.hpp"

namespace whipple::test {

/// The required thresholds: exact derivatives (AD) leave only round-off, so 12 digits; central
/// differences with Richardson extrapolation have an error of about eps^(4/5) (see
/// linearization.cpp), amplified by the recovery of M, C, K and by the fit, so 8.
inline double required_digits(DifferentiationMethod method) {
  return method == DifferentiationMethod::automatic ? 12.0 : 8.0;
}
/// The required bounds on the fit residual (relative) and on the coupling (dimensionless).
constexpr double kFitResidualLimit = 1e-10;
constexpr double kCouplingLimit = 1e-10;

inline std::string_view method_name(DifferentiationMethod method) {
  return method == DifferentiationMethod::automatic ? "AD" : "FD";
}

/// Every digit count of `check` at least required_digits, the fit residual and the coupling
/// within their bounds; prints what was found.
inline void expect_agreement(std::string_view bicycle, const validation::LinearizationCheck& check,
                             DifferentiationMethod method) {
  const double digits = required_digits(method);
  EXPECT_GE(check.digits.M, digits) << bicycle;
  EXPECT_GE(check.digits.C1, digits) << bicycle;
  EXPECT_GE(check.digits.K0, digits) << bicycle;
  EXPECT_GE(check.digits.K2, digits) << bicycle;
  EXPECT_GE(check.digits.eigenvalues, digits) << bicycle;
  EXPECT_LT(check.numerical.fit.relative_residual, kFitResidualLimit) << bicycle;
  EXPECT_LT(check.numerical.max_coupling_to_ignorable, kCouplingLimit) << bicycle;
  std::cout << "[ digits   ] " << bicycle << " " << method_name(method) << ": M " << check.digits.M << ", C1 "
            << check.digits.C1 << ", K0 " << check.digits.K0 << ", K2 " << check.digits.K2 << ", eigenvalues "
            << check.digits.eigenvalues << "; fit residual " << check.numerical.fit.relative_residual << ", coupling "
            << check.numerical.max_coupling_to_ignorable << "\n";
}

}  // namespace whipple::test
