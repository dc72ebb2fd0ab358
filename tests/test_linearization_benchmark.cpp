// On the two bicycles the paper prints values for: the numerical linearization of
// the nonlinear model (nonlinear/linearization*.hpp) against Appendix A (whipple::linear)
// and against the paper's printed matrices and eigenvalue tables (data/reference).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "linearization_expect.hpp"
#include "reference_data.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/validation/linearization_check.hpp"

namespace whipple {
namespace {

using validation::LinearizationCheck;

/// The paper prints 14 decimals: a printed value is off by up to half a unit of the last.
constexpr double kPrintedRounding = 5e-15;

struct PaperBicycle {
  std::string name;
  ParameterSet (*bicycle)();
  std::string matrices_file, weave_file, real_file;  // data/reference
};

const std::vector<PaperBicycle>& paper_bicycles() {
  static const std::vector<PaperBicycle> bicycles = {
      {"benchmark", benchmark_bicycle, "benchmark_matrices.json", "benchmark_table2b.json", "benchmark_table2c.json"},
      {"simplified", simplified_benchmark_bicycle, "simplified_matrices.json", "simplified_table3.json",
       "simplified_table4.json"},
  };
  return bicycles;
}

/// The table's speeds, v = 0, 1, ..., 10 m/s.
std::vector<double> table_speeds(const validation::PaperEigenvalueTable& table) {
  std::vector<double> speeds;
  for (const validation::PaperEigenvalueRow& row : table.rows) speeds.push_back(row.v);
  return speeds;
}

/// The four eigenvalues a table row prints: the weave pair and the two real roots, or, where
/// there is no weave (v = 0), the two real roots with both signs (Table 2(a): +-lambda_s1,
/// +-lambda_s2; Table 4 prints them as "+- x").
std::array<std::complex<double>, 4> printed_eigenvalues(const validation::PaperEigenvalueRow& row) {
  if (row.weave) return {*row.weave, std::conj(*row.weave), row.capsize, row.castering};
  return {row.capsize, -row.capsize, row.castering, -row.castering};
}

class LinearizationOfPaperBicycle : public ::testing::TestWithParam<PaperBicycle> {
 protected:
  void check(DifferentiationMethod method) const {
    const double digits = test::required_digits(method);
    const PaperBicycle& paper = GetParam();
    const ParameterSet bicycle = paper.bicycle();
    const validation::PaperEigenvalueTable table = test::reference_eigenvalue_table(paper.weave_file, paper.real_file);
    const std::vector<double> speeds = table_speeds(table);
    const LinearizationCheck check = validation::check_linearization(bicycle.values, speeds, method);

    // Against Appendix A, entry by entry, and the eigenvalues at every speed.
    test::expect_agreement(paper.name, check, method);

    // Against the printed matrices: the same digits, or the printed rounding.
    const validation::PaperMatrices printed = test::reference_matrices(paper.matrices_file);
    const auto expect_near_printed = [&](const Eigen::Matrix2d& numerical, const Eigen::Matrix2d& value,
                                         const char* name) {
      for (int k = 0; k < 4; ++k) {
        // The digits rule: relative, absolute where the entry is 0.
        const double scale = value.data()[k] == 0.0 ? 1.0 : std::abs(value.data()[k]);
        const double tolerance = std::pow(10.0, -digits) * scale + kPrintedRounding;
        EXPECT_NEAR(numerical.data()[k], value.data()[k], tolerance)
            << name << " entry " << k << ", " << printed.source;
      }
    };
    expect_near_printed(check.numerical.fit.M, printed.M, "M");
    expect_near_printed(check.numerical.fit.C1, printed.C1, "C1");
    expect_near_printed(check.numerical.fit.K0, printed.K0, "K0");
    expect_near_printed(check.numerical.fit.K2, printed.K2, "K2");

    // The eigenvalues of the numerical A against the printed tables.
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      const auto reference = printed_eigenvalues(table.rows[i]);
      const auto numerical = validation::matched_eigenvalues(check.numerical.state_spaces[i].A, reference);
      for (int k = 0; k < 4; ++k) {
        // Digits as in eigenvalue_digits: relative to max(|lambda|, 1/s).
        const double tolerance = std::pow(10.0, -digits) * std::max(std::abs(reference[k]), 1.0) + kPrintedRounding;
        EXPECT_LE(std::abs(numerical[k] - reference[k]), tolerance)
            << "v = " << speeds[i] << ": " << numerical[k] << " vs " << reference[k] << " (" << table.weave_source
            << "; " << table.real_source << ")";
      }
    }
  }
};

TEST_P(LinearizationOfPaperBicycle, AutomaticDifferentiationAgreesToTwelveDigits) {
  check(DifferentiationMethod::automatic);
}

TEST_P(LinearizationOfPaperBicycle, FiniteDifferencesAgreeToEightDigits) {
  check(DifferentiationMethod::finite_differences);
}

INSTANTIATE_TEST_SUITE_P(PaperBicycles, LinearizationOfPaperBicycle, ::testing::ValuesIn(paper_bicycles()),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace whipple
