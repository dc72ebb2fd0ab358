// Shared by the numerical tests: entrywise comparison of two matrices under a tolerance
// (relative, with an absolute floor below magnitude 1) that prints both matrices and their
// difference on failure, and the fewest digits of agreement for reporting it.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>

#include "whipple/validation/report.hpp"

namespace whipple::test {

/// The error of `actual` in the scale of the digits rule: relative to |expected| where
/// |expected| >= 1, absolute below.
inline double scaled_error(double expected, double actual) {
  return std::abs(actual - expected) / std::max(1.0, std::abs(expected));
}

/// Whether every entry satisfies |actual - expected| <= tolerance * max(1, |expected|)
/// (NaN and infinities fail). On failure the message names the first entry outside, and
/// prints both matrices and actual - expected with 17 significant digits.
template <class DerivedE, class DerivedA>
::testing::AssertionResult matrices_near(const Eigen::MatrixBase<DerivedE>& expected,
                                         const Eigen::MatrixBase<DerivedA>& actual, double tolerance) {
  if (expected.rows() != actual.rows() || expected.cols() != actual.cols())
    return ::testing::AssertionFailure() << "size mismatch: expected " << expected.rows() << "x" << expected.cols()
                                         << ", actual " << actual.rows() << "x" << actual.cols();
  for (Eigen::Index i = 0; i < expected.rows(); ++i)
    for (Eigen::Index j = 0; j < expected.cols(); ++j) {
      const double e = expected(i, j), a = actual(i, j);
      if (scaled_error(e, a) <= tolerance) continue;  // false for NaN: fails below
      std::ostringstream out;
      out << std::setprecision(17) << "entry (" << i << ", " << j << "): expected " << e << ", actual " << a
          << ", scaled error " << scaled_error(e, a) << " > tolerance " << tolerance << "\nexpected =\n"
          << expected << "\nactual =\n"
          << actual << "\nactual - expected =\n"
          << (actual - expected);
      return ::testing::AssertionFailure() << out.str();
    }
  return ::testing::AssertionSuccess();
}

/// The fewest digits of agreement (validation::agreement_digits, the report's definition)
/// over many comparisons, reported once: as a test property (in the XML report) and as one
/// line on stdout ("digits <label>: <min> over <n> values").
class DigitsReport {
 public:
  explicit DigitsReport(std::string label) : label_(std::move(label)) {}

  void add(double expected, double actual) {
    fewest_ = std::min(fewest_, validation::agreement_digits(expected, actual));
    ++count_;
  }
  template <class DerivedE, class DerivedA>
  void add(const Eigen::MatrixBase<DerivedE>& expected, const Eigen::MatrixBase<DerivedA>& actual) {
    for (Eigen::Index i = 0; i < expected.rows(); ++i)
      for (Eigen::Index j = 0; j < expected.cols(); ++j) add(expected(i, j), actual(i, j));
  }

  double fewest() const { return fewest_; }

  /// Records and prints the summary ("exact" when every value agreed to kExactDigits).
  void report() const {
    std::ostringstream text;
    if (fewest_ >= validation::kExactDigits)
      text << "exact";
    else
      text << std::fixed << std::setprecision(1) << fewest_;
    ::testing::Test::RecordProperty("digits " + label_, text.str());
    std::cout << "digits " << label_ << ": " << text.str() << " over " << count_ << " values\n";
  }

 private:
  std::string label_;
  double fewest_{validation::kExactDigits};
  int count_{0};
};

}  // namespace whipple::test
