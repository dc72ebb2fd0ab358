// M, C1, K0, K2 of (5.3) from Appendix A (linear/appendix_a.cpp) against the paper's
// printed values: (6.1)-(6.4) for the benchmark bicycle and the matrices of supplementary
// Appendix 5 for the simplified benchmark.
#include <gtest/gtest.h>

#include <string>

#include "matrix_compare.hpp"
#include "reference_data.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple {
namespace {

using test::kPrintedTolerance;  // 13 digits, the required threshold: reason in reference_data.hpp

// Every printed entry of the four matrices of `file` against those computed for `bicycle`.
void expect_printed_matrices(const ParameterSet& bicycle, const std::string& file) {
  const validation::PaperMatrices printed = test::reference_matrices(file);
  const LinearModel model = linear_model(bicycle.values);
  SCOPED_TRACE(printed.source);
  EXPECT_TRUE(test::matrices_near(printed.M, model.M, kPrintedTolerance)) << "M";
  EXPECT_TRUE(test::matrices_near(printed.C1, model.C1, kPrintedTolerance)) << "C1";
  EXPECT_TRUE(test::matrices_near(printed.K0, model.K0, kPrintedTolerance)) << "K0";
  EXPECT_TRUE(test::matrices_near(printed.K2, model.K2, kPrintedTolerance)) << "K2";
  test::DigitsReport digits(file);
  digits.add(printed.M, model.M);
  digits.add(printed.C1, model.C1);
  digits.add(printed.K0, model.K0);
  digits.add(printed.K2, model.K2);
  digits.report();
}

TEST(linearMatrices, BenchmarkReproducesEquations6_1To6_4) {
  expect_printed_matrices(benchmark_bicycle(), "benchmark_matrices.json");
}

TEST(linearMatrices, SimplifiedBenchmarkReproducesSupplementaryAppendix5) {
  expect_printed_matrices(simplified_benchmark_bicycle(), "simplified_matrices.json");
}

TEST(linearMatrices, StructuralZerosAreExact) {
  // (A 24)-(A 27): the first columns of K2 and C1's (1,1) entry are identically 0 (no
  // lean-rate or lean-angle terms at speed), and M, K0 are symmetric by construction.
  for (const ParameterSet& bicycle : test::test_bicycles().loaded) {
    SCOPED_TRACE(bicycle.name);
    const LinearModel model = linear_model(bicycle.values);
    EXPECT_EQ(model.K2(0, 0), 0.0);
    EXPECT_EQ(model.K2(1, 0), 0.0);
    EXPECT_EQ(model.C1(0, 0), 0.0);
    EXPECT_EQ(model.M(0, 1), model.M(1, 0));
    EXPECT_EQ(model.K0(0, 1), model.K0(1, 0));
  }
}

// A zero-radius wheel with a tiny spin inertia is refused by (A 18), and the message shows
// the value as written: six fixed decimals (std::to_string) would print 0.000000.
TEST(linearMatrices, ZeroRadiusSpinMessageShowsTheValue) {
  BicycleParameters p = benchmark_bicycle().values;
  p.rR = 0.0;
  p.IRyy = 1e-9;
  try {
    linear_model(p);
    ADD_FAILURE() << "a zero-radius wheel with IRyy = 1e-9 was accepted";
  } catch (const ParameterError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("IRyy = 1e-09"), std::string::npos) << message;
    EXPECT_EQ(message.find("0.000000"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace whipple
