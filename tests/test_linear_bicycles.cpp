// Every bicycle of data/bicycles that loads (and the built-in ones) gives a usable linear
// model: finite matrices, and finite eigenvalues with true eigenvectors at every speed;
// the two-mass skate's zero-radius wheels give zero gyrostatic coefficients.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include "reference_data.hpp"
#include "whipple/linear/appendix_a.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {
namespace {

TEST(linearBicycles, WaivedFilesAreTheDocumentedOnes) {
  // data/bicycles/README.md: Browser and Yellow have inertias no rigid body has and load with
  // accept_measured_inertia only; every other file loads without it.
  const std::vector<std::string> documented{"BrowserBenchmark.txt", "YellowBenchmark.txt"};
  EXPECT_EQ(test::test_bicycles().measured_inertia, documented);
}

class linearBicyclesEach : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(linearBicyclesEach, FiniteMatricesAndEigenpairs) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  EXPECT_TRUE(model.M.allFinite()) << model.M;
  EXPECT_TRUE(model.C1.allFinite()) << model.C1;
  EXPECT_TRUE(model.K0.allFinite()) << model.K0;
  EXPECT_TRUE(model.K2.allFinite()) << model.K2;
  const Eigen::Vector2d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(model.M).eigenvalues();
  const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * m(1) / m(0);
  double worst = 0.0;
  for (int i = -40; i <= 40; ++i) {
    const double v = 0.25 * i;
    const Eigen::Matrix4d A = state_matrix(model, v, bicycle.values.g);
    const double norm_A = A.cwiseAbs().rowwise().sum().maxCoeff();  // infinity norm
    for (const Eigenpair& p : eigen_analysis(model, v, bicycle.values.g).pairs) {
      EXPECT_TRUE(std::isfinite(p.value.real()) && std::isfinite(p.value.imag())) << "v = " << v << ": " << p.value;
      EXPECT_NEAR(p.vector.norm(), 1.0, 4.0 * std::numeric_limits<double>::epsilon());
      // A true eigenvector: x = (q, lambda q) is the null vector of P(lambda) (6.5), so
      // A x - lambda x = (0, -M^-1 P(lambda) q), zero up to the rounding of P's entries
      // (a few eps of their size) amplified by M^-1: eps times cond(M) in units of |A|.
      const double residual = (A * p.vector - p.value * p.vector).norm() / (norm_A + std::abs(p.value));
      worst = std::max(worst, residual);
      EXPECT_LE(residual, tolerance) << "v = " << v << ", lambda = " << p.value;
    }
  }
  std::cout << "eigenpairs " << bicycle.name
            << ": worst |A x - lambda x| / (|A| + |lambda|) = " << worst / std::numeric_limits<double>::epsilon()
            << " eps\n";
}

INSTANTIATE_TEST_SUITE_P(, linearBicyclesEach, ::testing::ValuesIn(test::test_bicycles().loaded), test::bicycle_name);

TEST(linearBicycles, TwoMassSkateHasNoGyrostaticTerms) {
  // (A 18) with rR = rF = 0 and IRyy = IFyy = 0: no spin momentum, S = 0 (not 0/0).
  const AppendixA a = appendix_a(test::test_bicycle("TmsBenchmark").values);
  EXPECT_EQ(a.SR, 0.0);
  EXPECT_EQ(a.SF, 0.0);
  EXPECT_EQ(a.ST, 0.0);
}

}  // namespace
}  // namespace whipple
