// The pieces of the numerical linearization on their own: the recovery of (5.3) from A and B,
// the fit, its refusal of samples that cannot separate the matrices, and the Jacobian away
// from upright straight running (where the ignorable coordinates still do not appear).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "whipple/common/error.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/nonlinear/linearization.hpp"
#include "whipple/nonlinear/linearization_fit.hpp"

namespace whipple {
namespace {

const BicycleParameters kBenchmark = benchmark_bicycle().values;

/// max |a - b| / max |b|.
double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

/// The analytic state space at (v, g), as the numerical one would give it.
LateralStateSpace analytic_state_space(const LinearModel& model, double v, double g) {
  return {state_matrix(model, v, g), input_matrix(model)};
}

TEST(LinearizationPieces, CanonicalFormInvertsTheStateSpaceForm) {
  // Round-off only: an inverse of the 2x2 M^-1 and two 2x2 products, condition number of
  // M about 1e3, so 1e-12 relative.
  const LinearModel model = linear_model(kBenchmark);
  for (const double v : {0.0, 3.0, -7.5}) {
    const CanonicalForm form = canonical_form(analytic_state_space(model, v, kBenchmark.g));
    EXPECT_LT(relative_error(form.M, model.M), 1e-12);
    if (v == 0.0) {
      EXPECT_EQ(form.C, Eigen::Matrix2d::Zero());  // A_22 = -M^-1 v C1 is exactly 0
    } else {
      EXPECT_LT(relative_error(form.C, v * model.C1), 1e-12);
    }
    EXPECT_LT(relative_error(form.K, kBenchmark.g * model.K0 + v * v * model.K2), 1e-12);
  }
}

TEST(LinearizationPieces, FitRecoversTheMatricesOfExactSamples) {
  // Exact samples of (5.3): the fit's least-squares solution is exact, so what remains is the
  // round-off of the dense QR (1e-15 relative times the conditioning of the speeds' design,
  // below 100 here): 1e-12.
  const LinearModel model = linear_model(kBenchmark);
  std::vector<CanonicalSample> samples;
  for (const double g : {kBenchmark.g, 2.0 * kBenchmark.g}) {
    for (const double v : {0.0, 2.0, 5.0, 10.0}) {
      samples.push_back({v, g, {model.M, v * model.C1, g * model.K0 + v * v * model.K2}});
    }
  }
  const FittedLinearModel fit = fit_linear_model(samples);
  EXPECT_LT(relative_error(fit.M, model.M), 1e-12);
  EXPECT_LT(relative_error(fit.C1, model.C1), 1e-12);
  EXPECT_LT(relative_error(fit.K0, model.K0), 1e-12);
  EXPECT_LT(relative_error(fit.K2, model.K2), 1e-12);
  EXPECT_LT(fit.relative_residual, 1e-12);

  // A sample off the (5.3) dependence shows in the residual.
  samples.back().form.K(0, 1) *= 1.001;
  EXPECT_GT(fit_linear_model(samples).relative_residual, 1e-6);
}

TEST(LinearizationPieces, FitRefusesSamplesThatCannotSeparateTheMatrices) {
  const LinearModel model = linear_model(kBenchmark);
  const auto sample = [&](double v, double g) {
    return CanonicalSample{v, g, {model.M, v * model.C1, g * model.K0 + v * v * model.K2}};
  };
  const std::vector<CanonicalSample> standing = {sample(0.0, 9.81), sample(0.0, 5.0)};  // no C1
  EXPECT_THROW(fit_linear_model(standing), InputError);
  // (g, v^2) = (9.81, 4) and (19.62, 8) are proportional: K0 and K2 are not separable.
  const std::vector<CanonicalSample> proportional = {sample(2.0, 9.81), sample(std::sqrt(8.0), 19.62)};
  EXPECT_THROW(fit_linear_model(proportional), InputError);
  const std::vector<double> zero_speeds = {0.0, -0.0};
  EXPECT_THROW(numerical_linearization(kBenchmark, zero_speeds, DifferentiationMethod::automatic), InputError);
}

// A separable set of samples with one NaN entry: Ceres cannot evaluate the residuals, its
// summary says the solution is unusable, and the fit refuses to return it.
TEST(LinearizationPieces, FitReportsCeresFailure) {
  const LinearModel model = linear_model(kBenchmark);
  const auto sample = [&](double v, double g) {
    return CanonicalSample{v, g, {model.M, v * model.C1, g * model.K0 + v * v * model.K2}};
  };
  std::vector<CanonicalSample> samples = {sample(2.0, 9.81), sample(2.0, 19.62)};
  samples[1].form.K(0, 1) = std::numeric_limits<double>::quiet_NaN();
  try {
    fit_linear_model(samples);
    ADD_FAILURE() << "a fit with a NaN sample returned";
  } catch (const ComputationError& error) {
    EXPECT_EQ(error.kind(), ErrorKind::computation);
    EXPECT_NE(std::string(error.what()).find("Ceres Solver Report"), std::string::npos) << error.what();
  }
}

TEST(LinearizationPieces, AwayFromUprightRunningBothMethodsAgreeAndTheIgnorableCoordinatesDoNotAppear) {
  const WhippleModel model(kBenchmark);
  OperatingPoint point;  // leaned, steered, turning, rolling and pushed
  point.coordinates << 3.0, -2.0, 0.7, 0.1, -0.2, 1.3, -2.1;
  point.speeds << 0.3, -0.1, -4.0 / kBenchmark.rR;
  point.inputs = {1.0, 0.5, 0.2};
  const AccelerationJacobian ad = acceleration_jacobian(model, point, DifferentiationMethod::automatic);
  const AccelerationJacobian fd = acceleration_jacobian(model, point, DifferentiationMethod::finite_differences);
  // FD error about eps^(4/5) = 3e-13 of each variable's scale (linearization.cpp), times the
  // size of the fifth derivatives there: 1e-9 relative to the largest entry leaves room.
  EXPECT_LT(relative_error(fd, ad), 1e-9);
  // Section 4(c): x_P, y_P, psi, theta_R, theta_F appear in no dynamics equation, at any
  // state: their columns vanish to round-off of the largest entry (1e-13: a few eps times
  // the O(100) terms of each acceleration).
  const double scale = ad.cwiseAbs().maxCoeff();
  for (const int column : {kLinXP, kLinYP, kLinPsi, kLinThetaR, kLinThetaF}) {
    EXPECT_LT(ad.col(column).cwiseAbs().maxCoeff(), 1e-13 * scale) << "column " << column;
  }
  // The lateral A and B are the lateral rows and columns of the full Jacobian (the same
  // derivatives, seeded in a narrower Jet: equal to round-off).
  const LateralStateSpace lateral = linearize(model, point, DifferentiationMethod::automatic);
  const LateralStateSpace from_full = lateral_state_space(ad);
  EXPECT_LT(relative_error(lateral.A, from_full.A), 1e-14);
  EXPECT_LT(relative_error(lateral.B, from_full.B), 1e-14);
}

}  // namespace
}  // namespace whipple
