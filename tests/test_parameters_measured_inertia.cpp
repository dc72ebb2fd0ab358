// ValidationOptions::accept_measured_inertia and inertia_violations
// (whipple/core/validate_parameters.hpp): the two measured bicycles whose inertias break the
// triangle inequality of Table 1's caption (data/bicycles/README.md) load with it and are
// described right; every other rule stays.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "test_parameters_expect.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {
namespace {

using test::expect_parameter_error;
using P = BicycleParameters;

constexpr ValidationOptions kAccept{.accept_measured_inertia = true};

std::string measured(const std::string& file) { return (data_directory() / "bicycles" / file).string(); }

// A frame's tensor entries, in the order (xx, yy, zz, xz).
using Entries = std::array<double P::*, 4>;
constexpr Entries kFrameB{&P::IBxx, &P::IByy, &P::IBzz, &P::IBxz};
constexpr Entries kFrameH{&P::IHxx, &P::IHyy, &P::IHzz, &P::IHxz};

// The reference, computed apart from the library's closed form (mean +- hypot): the xz block's
// eigenvalues by Eigen's SelfAdjointEigenSolver, with yy, sorted.
std::array<double, 3> reference_moments(const P& p, const Entries& e) {
  Eigen::Matrix2d block;
  block << p.*e[0], p.*e[3], p.*e[3], p.*e[2];
  const Eigen::Vector2d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(block).eigenvalues();
  std::array<double, 3> moments{eigenvalues(0), eigenvalues(1), p.*e[1]};
  std::sort(moments.begin(), moments.end());
  return moments;
}

double reference_excess(const P& p, const Entries& e) {
  const std::array<double, 3> m = reference_moments(p, e);
  return m[2] - m[0] - m[1];
}

// Both algorithms are backward stable: each moment is exact for a tensor within a few eps of
// the given one, so they differ by a few eps times the largest entry (1.3 kg m^2 for Browser).
// 64 eps covers the sum of their roundings with room; an error in the formula is off by far
// more (the excess is 1e13 eps).
double moment_tolerance(const P& p, const Entries& e) {
  double scale = 0.0;
  for (double P::*member : e) scale = std::max(scale, std::abs(p.*member));
  return 64.0 * std::numeric_limits<double>::epsilon() * scale;
}

struct Expected {
  const char* file;
  const char* body;
  const char* fields;
  Entries entries;
  double sigmas_low, sigmas_high;  // data/bicycles/README.md: about five; below one
};

constexpr Expected kMeasured[] = {
    {"BrowserBenchmark.txt", "rear frame B", "IBxx, IByy, IBzz, IBxz", kFrameB, 5.0, 5.5},
    {"YellowBenchmark.txt", "front frame H", "IHxx, IHyy, IHzz, IHxz", kFrameH, 0.8, 1.0},
};

TEST(parametersMeasuredInertia, RefusedByDefault) {
  for (const Expected& bicycle : kMeasured)
    expect_parameter_error([&] { load_bicycle(measured(bicycle.file)); }, ParameterRule::inertia_triangle,
                           measured(bicycle.file), bicycle.fields);
}

TEST(parametersMeasuredInertia, RefusalNamesTheWayOutOnlyWhereItHelps) {
  const ParameterError triangle("b.txt", "IBxx, IByy, IBzz, IBxz", ParameterRule::inertia_triangle, "moments", 3);
  const ParameterError hinted = with_measured_inertia_hint(triangle, "--accept-measured-inertia");
  EXPECT_EQ(hinted.rule(), triangle.rule());
  EXPECT_EQ(hinted.field(), triangle.field());
  EXPECT_EQ(hinted.line(), triangle.line());
  EXPECT_EQ(hinted.detail(),
            "moments; --accept-measured-inertia loads a measured bicycle that breaks it, with a warning");
  const ParameterError wheel("b.txt", "IRyy", ParameterRule::wheel_axial_inertia, "IRyy = 0.3 > 2 IRxx = 0.18");
  EXPECT_NE(std::string(with_measured_inertia_hint(wheel, "X").what()).find("; X loads"), std::string::npos);
  const ParameterError negative("b.txt", "IRxx", ParameterRule::negative_inertia, "IRxx = -1");
  EXPECT_STREQ(with_measured_inertia_hint(negative, "X").what(), negative.what());
}

TEST(parametersMeasuredInertia, LoadWithTheOptionAndNameTheBody) {
  for (const Expected& bicycle : kMeasured) {
    SCOPED_TRACE(bicycle.file);
    const ParameterSet set = load_bicycle(measured(bicycle.file), kAccept);
    const std::vector<InertiaViolation> violations = inertia_violations(set);
    ASSERT_EQ(violations.size(), 1u);
    const InertiaViolation& v = violations.front();
    EXPECT_EQ(v.body, bicycle.body);
    EXPECT_EQ(v.fields, bicycle.fields);
    const std::array<double, 3> moments = reference_moments(set.values, bicycle.entries);
    const double tolerance = moment_tolerance(set.values, bicycle.entries);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(v.principal_moments[i], moments[i], tolerance) << i;
    // The excess is a sum of three moments: three times their tolerance.
    EXPECT_NEAR(v.excess, moments[2] - moments[0] - moments[1], 3.0 * tolerance);
    ASSERT_TRUE(v.sigma.has_value());
    EXPECT_GT(v.excess / *v.sigma, bicycle.sigmas_low);
    EXPECT_LT(v.excess / *v.sigma, bicycle.sigmas_high);
  }
}

TEST(parametersMeasuredInertia, WarningText) {
  const std::string browser = measured("BrowserBenchmark.txt");
  EXPECT_EQ(inertia_violations(load_bicycle(browser, kAccept)).at(0).message(browser),
            browser +
                ": rear frame B (IBxx, IByy, IBzz, IBxz): principal moments 0.48066, 0.80576, 1.3164 break "
                "the triangle inequality by 0.030 kg m^2 (5.2 standard deviations of the uncertainties)");
  const std::string yellow = measured("YellowBenchmark.txt");
  EXPECT_EQ(inertia_violations(load_bicycle(yellow, kAccept)).at(0).message(yellow),
            yellow +
                ": front frame H (IHxx, IHyy, IHzz, IHxz): principal moments 0.026077, 0.12001, 0.14836 break "
                "the triangle inequality by 0.0023 kg m^2 (0.9 standard deviations of the uncertainties)");
}

// The standard deviation's gradient, one entry at a time: with that entry's uncertainty 1 and
// the others' 0, sigma is |de/dx| (inertia_violations.cpp), here against central differences
// of the reference excess. Step h = 1e-6 kg m^2: the truncation error h^2 e''' / 6 is below
// 1e-9 (e''' ~ 1/r^2 < 1e3 for the xz radius r > 0.05 of these tensors) and the rounding error,
// eps times the tensor's scale (1.3 kg m^2 at most) over h, below 1e-9, so 1e-8 bounds the
// difference with room.
void expect_gradient_matches_differences(ParameterSet set, const Entries& entries) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    SCOPED_TRACE(field_of(entries[i]).name);
    for (double P::*member : entries) set.set_uncertainty(member, 0.0);
    set.set_uncertainty(entries[i], 1.0);
    const std::vector<InertiaViolation> violations = inertia_violations(set);
    ASSERT_EQ(violations.size(), 1u);
    ASSERT_TRUE(violations[0].sigma.has_value());
    const double h = 1e-6;
    P plus = set.values, minus = set.values;
    plus.*entries[i] += h;
    minus.*entries[i] -= h;
    const double difference = (reference_excess(plus, entries) - reference_excess(minus, entries)) / (2.0 * h);
    EXPECT_NEAR(*violations[0].sigma, std::abs(difference), 1e-8);
  }
}

TEST(parametersMeasuredInertia, SigmaGradientMatchesCentralDifferences) {
  // Browser: IByy is the largest moment (gradient -1, 1, -1, 0); Yellow: the xz block's larger
  // eigenvalue is (a gradient through the radius).
  for (const Expected& bicycle : kMeasured) {
    SCOPED_TRACE(bicycle.file);
    expect_gradient_matches_differences(load_bicycle(measured(bicycle.file), kAccept), bicycle.entries);
  }
}

TEST(parametersMeasuredInertia, WheelViolation) {
  // IRyy = 0.3 > 2 IRxx = 0.18: e = IRyy - 2 IRxx = 0.12, de/dIRxx = -2, de/dIRyy = 1, so with
  // sigmas 0.01 and 0.02: sigma_e = sqrt(0.02^2 + 0.02^2). Tolerance: a few roundings of 0.3.
  ParameterSet set = benchmark_bicycle();
  set.values.IRxx = 0.09;
  set.values.IRyy = 0.3;
  set.set_uncertainty(&P::IRxx, 0.01);
  set.set_uncertainty(&P::IRyy, 0.02);
  expect_parameter_error([&] { validate(set, "wheel.txt"); }, ParameterRule::wheel_axial_inertia, "wheel.txt", "IRyy");
  EXPECT_NO_THROW(validate(set, "wheel.txt", kAccept));
  const std::vector<InertiaViolation> violations = inertia_violations(set);
  ASSERT_EQ(violations.size(), 1u);
  EXPECT_EQ(violations[0].body, "rear wheel R");
  EXPECT_EQ(violations[0].fields, "IRxx, IRyy");
  EXPECT_EQ(violations[0].principal_moments, (std::array<double, 3>{0.09, 0.09, 0.3}));
  const double tolerance = 4.0 * std::numeric_limits<double>::epsilon() * 0.3;
  EXPECT_NEAR(violations[0].excess, 0.12, tolerance);
  ASSERT_TRUE(violations[0].sigma.has_value());
  EXPECT_NEAR(*violations[0].sigma, std::hypot(0.02, 0.02), tolerance);
}

TEST(parametersMeasuredInertia, SigmaUnknownOrZero) {
  ParameterSet set = load_bicycle(measured("BrowserBenchmark.txt"), kAccept);
  set.set_uncertainty(&P::IBxz, std::nullopt);
  EXPECT_EQ(inertia_violations(set).at(0).sigma, std::nullopt);
  EXPECT_NE(inertia_violations(set).at(0).message("b").find("(no uncertainties known)"), std::string::npos);
  for (double P::*member : kFrameB) set.set_uncertainty(member, 0.0);
  EXPECT_EQ(inertia_violations(set).at(0).sigma, 0.0);
  EXPECT_NE(inertia_violations(set).at(0).message("b").find("(the uncertainties are 0)"), std::string::npos);
}

TEST(parametersMeasuredInertia, ViolationsAreWhatValidateRefuses) {
  // Across the boundary IByy = IBxx + IBzz of the benchmark's rear frame (its largest moment,
  // 11.0 against 9.2 + 2.8 = 12.0, since the xz coupling leaves the block's trace), in ulps
  // and in larger steps: refused without the option exactly where a violation is listed.
  const ParameterSet benchmark = benchmark_bicycle();
  const double boundary = benchmark.values.IBxx + benchmark.values.IBzz;
  std::vector<double> values{boundary};
  double up = boundary, down = boundary;
  for (int i = 0; i < 64; ++i) {
    up = std::nextafter(up, 100.0);
    down = std::nextafter(down, 0.0);
    values.insert(values.end(), {up, down});
  }
  values.insert(values.end(), {boundary * (1 + 1e-12), boundary * (1 + 1e-6), boundary * 1.1});
  int refused = 0;
  for (double IByy : values) {
    ParameterSet set = benchmark;
    set.values.IByy = IByy;
    bool refused_here = false;
    try {
      validate(set, "b");
    } catch (const ParameterError& error) {
      EXPECT_EQ(error.rule(), ParameterRule::inertia_triangle) << error.what();
      refused_here = true;
    }
    if (refused_here) ++refused;
    EXPECT_EQ(refused_here, !inertia_violations(set).empty()) << format_short(IByy);
    EXPECT_NO_THROW(validate(set, "b", kAccept)) << format_short(IByy);
  }
  EXPECT_GE(refused, 3);  // the larger steps at least
  EXPECT_TRUE(inertia_violations(benchmark).empty());
  EXPECT_TRUE(inertia_violations(simplified_benchmark_bicycle()).empty());
}

TEST(parametersMeasuredInertia, NegativeMomentsStillRefused) {
  BicycleParameters p = load_bicycle(measured("BrowserBenchmark.txt"), kAccept).values;
  p.IHxz = 0.3;  // the front frame's xz block [[0.25, 0.3], [0.3, 0.096]] has a negative eigenvalue
  expect_parameter_error([&] { validate(p, "b", kAccept); }, ParameterRule::negative_inertia, "b",
                         "IHxx, IHyy, IHzz, IHxz");
  p = benchmark_bicycle().values;
  p.IByy = -1.0;
  expect_parameter_error([&] { validate(p, "b", kAccept); }, ParameterRule::negative_inertia, "b",
                         "IBxx, IByy, IBzz, IBxz");
  p = benchmark_bicycle().values;
  p.IFxx = -0.1;
  expect_parameter_error([&] { validate(p, "b", kAccept); }, ParameterRule::negative_inertia, "b", "IFxx");
}

TEST(parametersMeasuredInertia, OtherRulesStay) {
  BicycleParameters p = load_bicycle(measured("BrowserBenchmark.txt"), kAccept).values;
  p.w = 0.0;
  expect_parameter_error([&] { validate(p, "b", kAccept); }, ParameterRule::wheel_base, "b", "w");
  p = benchmark_bicycle().values;
  p.mB = -1.0;
  expect_parameter_error([&] { validate(p, "b", kAccept); }, ParameterRule::negative_mass, "b", "mB");
}

}  // namespace
}  // namespace whipple
