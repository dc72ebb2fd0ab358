// One test for each rule of validate() (whipple/core/validate_parameters.hpp), and the boundary
// cases that must pass exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "test_parameters_expect.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {
namespace {

using test::expect_parameter_error;

constexpr const char* kValidatedSource = "test-bicycle.txt";

// Expects validate(p) to refuse p for `rule`, naming `field`.
void expect_refused(const BicycleParameters& p, ParameterRule rule, std::string_view field) {
  expect_parameter_error([&] { validate(p, kValidatedSource); }, rule, kValidatedSource, field);
}

BicycleParameters benchmark_values() { return benchmark_bicycle().values; }

TEST(parametersValidation, BuiltInBicyclesAreValid) {
  EXPECT_NO_THROW(validate(benchmark_bicycle(), "benchmark"));
  EXPECT_NO_THROW(validate(simplified_benchmark_bicycle(), "simplified"));
}

TEST(parametersValidation, EveryFieldMustBeFinite) {
  for (const ParameterField& field : kParameterFields)
    for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity()}) {
      BicycleParameters p = benchmark_values();
      p.*field.member = bad;
      expect_refused(p, ParameterRule::not_finite, field.name);
    }
}

TEST(parametersValidation, MassMustNotBeNegative) {
  BicycleParameters p = benchmark_values();
  p.mH = -4.0;
  expect_refused(p, ParameterRule::negative_mass, "mH");
}

TEST(parametersValidation, RadiusMustNotBeNegative) {
  BicycleParameters p = benchmark_values();
  p.rF = -0.35;
  expect_refused(p, ParameterRule::negative_radius, "rF");
}

TEST(parametersValidation, FramePrincipalMomentMustNotBeNegative) {
  // Positive diagonal, but the xz block [[0.05, 0.06], [0.06, 0.01]] has eigenvalue
  // 0.03 - 0.063 < 0.
  BicycleParameters p = benchmark_values();
  p.IHxx = 0.05;
  p.IHzz = 0.01;
  p.IHxz = 0.06;
  expect_refused(p, ParameterRule::negative_inertia, "IHxx, IHyy, IHzz, IHxz");
}

TEST(parametersValidation, WheelInertiaMustNotBeNegative) {
  BicycleParameters p = benchmark_values();
  p.IRxx = -0.0603;
  expect_refused(p, ParameterRule::negative_inertia, "IRxx");
  p = benchmark_values();
  p.IFyy = -0.28;
  expect_refused(p, ParameterRule::negative_inertia, "IFyy");
}

TEST(parametersValidation, FrameMomentAboutYMustNotExceedTheOtherTwo) {
  // The benchmark's B has principal moments 10 and 2 in the xz plane (Table 1 caption).
  BicycleParameters p = benchmark_values();
  p.IByy = 12.5;
  expect_refused(p, ParameterRule::inertia_triangle, "IBxx, IByy, IBzz, IBxz");
}

TEST(parametersValidation, FrameMomentInXzPlaneMustNotExceedTheOtherTwo) {
  // H's xz block has principal moments 0.06 and 0.006; with IHyy = 0.05 the larger one
  // exceeds 0.006 + 0.05.
  BicycleParameters p = benchmark_values();
  p.IHyy = 0.05;
  expect_refused(p, ParameterRule::inertia_triangle, "IHxx, IHyy, IHzz, IHxz");
}

TEST(parametersValidation, WheelAxialInertiaMustNotExceedTwiceDiametral) {
  BicycleParameters p = benchmark_values();
  p.IRxx = 0.09;
  p.IRyy = 0.3;
  try {
    validate(p, "BrowserBenchmark.txt");
    ADD_FAILURE() << "IRyy > 2 IRxx accepted";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.rule(), ParameterRule::wheel_axial_inertia);
    EXPECT_STREQ(error.what(),
                 "BrowserBenchmark.txt: IRyy: a wheel's axial inertia must not exceed twice "
                 "its diametral inertia (IRyy = 0.3 > 2 IRxx = 0.18)");
  }
  p = benchmark_values();
  p.IFyy = std::nextafter(2.0 * p.IFxx, 1.0);  // one ulp over the planar wheel
  expect_refused(p, ParameterRule::wheel_axial_inertia, "IFyy");
}

TEST(parametersValidation, SteerTiltMustLieInOpenInterval) {
  // std::numbers::pi / 2 is the double nearest pi/2: treated as the boundary itself.
  for (double lambda : {std::numbers::pi / 2, -std::numbers::pi / 2, 2.0, -3.0}) {
    BicycleParameters p = benchmark_values();
    p.lambda = lambda;
    expect_refused(p, ParameterRule::steer_tilt_range, "lam");
  }
  BicycleParameters p = benchmark_values();
  p.lambda = std::nextafter(std::numbers::pi / 2, 0.0);
  EXPECT_NO_THROW(validate(p, kValidatedSource));
}

TEST(parametersValidation, WheelBaseMustBePositive) {
  for (double w : {0.0, -1.02}) {
    BicycleParameters p = benchmark_values();
    p.w = w;
    expect_refused(p, ParameterRule::wheel_base, "w");
  }
}

TEST(parametersValidation, BicycleMustHaveSomeMass) {
  BicycleParameters p = benchmark_values();
  p.mR = p.mB = p.mH = p.mF = 0.0;
  expect_refused(p, ParameterRule::no_mass, "mR, mB, mH, mF");
}

TEST(parametersValidation, GravityMustNotBeNegative) {
  BicycleParameters p = benchmark_values();
  p.g = -9.81;
  expect_refused(p, ParameterRule::negative_gravity, "g");
  p.g = 0.0;  // weightless is a legal (if odd) model
  EXPECT_NO_THROW(validate(p, kValidatedSource));
}

TEST(parametersValidation, ZeroRadiusWheelMustHaveNoAxialInertia) {
  BicycleParameters p = benchmark_values();
  p.rR = 0.0;
  expect_refused(p, ParameterRule::zero_radius_spin, "IRyy");
  p.IRyy = 0.0;  // the two-mass skate's wheel: S_R = IRyy / rR is then 0
  EXPECT_NO_THROW(validate(p, kValidatedSource));
}

TEST(parametersValidation, UncertaintyMustBeFiniteAndNotNegative) {
  ParameterSet set = benchmark_bicycle();
  set.set_uncertainty(&BicycleParameters::IBxx, -0.01);
  expect_parameter_error([&] { validate(set, kValidatedSource); }, ParameterRule::negative_uncertainty,
                         kValidatedSource, "IBxx");
  set.set_uncertainty(&BicycleParameters::IBxx, std::numeric_limits<double>::quiet_NaN());
  expect_parameter_error([&] { validate(set, kValidatedSource); }, ParameterRule::not_finite, kValidatedSource, "IBxx");
}

TEST(parametersValidation, BoundaryCasesPassExactly) {
  // The simplified benchmark: planar wheels (Iyy = 2 Ixx), zero tensors for B and H.
  EXPECT_NO_THROW(validate(simplified_benchmark_bicycle().values, kValidatedSource));
  // Planar laminae in the xz plane (Iyy = sum of the in-plane principal moments) at many
  // rotation angles: on the triangle boundary up to rounding, so they must pass.
  std::mt19937_64 random(20070915);
  std::uniform_real_distribution<double> moment(0.01, 10.0), angle(-3.2, 3.2);
  for (int trial = 0; trial < 1000; ++trial) {
    BicycleParameters p = benchmark_values();
    const double a = moment(random), c = moment(random), theta = angle(random);
    const double cos = std::cos(theta), sin = std::sin(theta);
    p.IBxx = a * cos * cos + c * sin * sin;
    p.IBzz = a * sin * sin + c * cos * cos;
    p.IBxz = (a - c) * sin * cos;
    p.IByy = a + c;
    EXPECT_NO_THROW(validate(p, kValidatedSource)) << "a = " << a << ", c = " << c << ", theta = " << theta;
  }
  // A thin rod along x: principal moments (0, m, m).
  BicycleParameters rod = benchmark_values();
  rod.IHxx = 0.0;
  rod.IHyy = rod.IHzz = 0.06;
  rod.IHxz = 0.0;
  EXPECT_NO_THROW(validate(rod, kValidatedSource));
}

}  // namespace
}  // namespace whipple
