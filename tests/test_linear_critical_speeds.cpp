// The critical speeds (whipple/linear/critical_speeds.hpp) against Table 2(a), and, for every test
// bicycle, that each speed found is the event it names and each absent speed is absent.
#include <gtest/gtest.h>

#include <Eigen/LU>  // determinant()

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>

#include "matrix_compare.hpp"
#include "reference_data.hpp"
#include "whipple/common/error.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/brent.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {
namespace {

using test::kPrintedTolerance;  // 13 digits, the required threshold: reason in reference_data.hpp
using test::scaled_error;

constexpr int kWeaveSlot = 0, kCapsizeSlot = 2;  // slots at v >= 0 (EigenAnalysis)

int weave_count(const EigenAnalysis& e) {
  return static_cast<int>(
      std::count_if(e.pairs.begin(), e.pairs.end(), [](const Eigenpair& p) { return p.mode == Mode::weave; }));
}

void expect_printed(const char* name, double printed, std::optional<double> computed, test::DigitsReport& digits) {
  ASSERT_TRUE(computed.has_value()) << name << " absent";
  EXPECT_LE(scaled_error(printed, *computed), kPrintedTolerance)
      << name << ": printed " << printed << ", computed " << *computed;
  digits.add(printed, *computed);
}

TEST(linearCriticalSpeeds, BenchmarkTable2a) {
  const validation::PaperCharacteristicValues printed = test::reference_characteristic_values("benchmark_table2a.json");
  SCOPED_TRACE(printed.source);
  const ParameterSet bicycle = benchmark_bicycle();
  const LinearModel model = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  const CriticalSpeeds speeds = critical_speeds(model, g);
  test::DigitsReport speed_digits("benchmark_table2a.json v_d, v_w, v_c");
  expect_printed("v_d", printed.v_d, speeds.v_d, speed_digits);
  expect_printed("v_w", printed.v_w, speeds.v_w, speed_digits);
  expect_printed("v_c", printed.v_c, speeds.v_c, speed_digits);
  speed_digits.report();

  test::DigitsReport root_digits("benchmark_table2a.json lambda_d, lambda_w, lambda_c");
  expect_printed("lambda_d", printed.lambda_d, speeds.lambda_d, root_digits);
  expect_printed("Im lambda_w", printed.lambda_w_im, speeds.omega_w, root_digits);
  // The printed zeros, from the eigenvalues at the computed speeds: Re of the weave at
  // v_w and the capsize root at v_c (absolute 1e-13: the printed value is below 1).
  ASSERT_TRUE(speeds.v_w && speeds.v_c);
  const EigenAnalysis at_w = eigen_analysis(model, *speeds.v_w, g);
  ASSERT_EQ(at_w.pairs[kWeaveSlot].mode, Mode::weave);
  expect_printed("Re lambda_w", printed.lambda_w_re, at_w.pairs[kWeaveSlot].value.real(), root_digits);
  expect_printed("Im lambda_w (eigenvalue)", printed.lambda_w_im, at_w.pairs[kWeaveSlot].value.imag(), root_digits);
  const EigenAnalysis at_c = eigen_analysis(model, *speeds.v_c, g);
  ASSERT_EQ(at_c.pairs[kCapsizeSlot].mode, Mode::capsize);
  EXPECT_EQ(at_c.pairs[kCapsizeSlot].value.imag(), 0.0);
  expect_printed("lambda_c", printed.lambda_c, at_c.pairs[kCapsizeSlot].value.real(), root_digits);
  root_digits.report();

  ASSERT_TRUE(speeds.self_stable_range().has_value());
  EXPECT_EQ(*speeds.self_stable_range(), std::make_pair(*speeds.v_w, *speeds.v_c));
}

// The speeds are converged to machine precision, so each event happens between
// v (1 - h) and v (1 + h) for h = 1e-10: there the eigenvalues that change sign or type
// move by ~1e-10 |v dlambda/dv| (v_w, v_c) or ~1e-5 (the square root at the double root
// v_d), far above their rounding (~1e-15 |lambda|).
constexpr double kBracket = 1e-10;

class linearCriticalSpeedsEveryBicycle : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(linearCriticalSpeedsEveryBicycle, EachSpeedFoundIsItsEvent) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  const CriticalSpeeds speeds = critical_speeds(model, g);
  const auto below = [&](double v) { return eigen_analysis(model, v * (1.0 - kBracket), g); };
  const auto above = [&](double v) { return eigen_analysis(model, v * (1.0 + kBracket), g); };
  if (speeds.v_d) {
    EXPECT_EQ(weave_count(below(*speeds.v_d)), 0);
    EXPECT_EQ(weave_count(above(*speeds.v_d)), 2);
    ASSERT_TRUE(speeds.lambda_d.has_value());
    // The two roots that merge straddle lambda_d just below v_d.
    const EigenAnalysis e = below(*speeds.v_d);
    EXPECT_LT(std::min(e.pairs[0].value.real(), e.pairs[1].value.real()), *speeds.lambda_d);
    EXPECT_GT(std::max(e.pairs[0].value.real(), e.pairs[1].value.real()), *speeds.lambda_d);
  }
  if (speeds.v_w) {
    EXPECT_GT(below(*speeds.v_w).pairs[kWeaveSlot].value.real(), 0.0);
    EXPECT_LT(above(*speeds.v_w).pairs[kWeaveSlot].value.real(), 0.0);
    ASSERT_TRUE(speeds.omega_w.has_value());
  }
  if (speeds.v_c) {
    const double before = below(*speeds.v_c).pairs[kCapsizeSlot].value.real();
    const double after = above(*speeds.v_c).pairs[kCapsizeSlot].value.real();
    EXPECT_LT(before * after, 0.0) << before << " -> " << after;
  }
  const auto text = [](std::optional<double> v) {
    std::ostringstream out;
    if (v)
      out << std::setprecision(15) << *v;
    else
      out << "absent";
    return out.str();
  };
  std::cout << "critical speeds " << bicycle.name << ": v_d = " << text(speeds.v_d) << ", v_w = " << text(speeds.v_w)
            << ", v_c = " << text(speeds.v_c) << "\n";
}

// The two-mass skate has a weave that forms and stabilizes but no capsize speed. A root
// crosses 0 where the constant coefficient of (6.5), a0(v) = det(g K0 + v^2 K2), does.
// With K2's first column 0, (A 22)-(A 24) give
//   a0(v) = g^2 det K0 + v^2 g (cos(lambda) / w) (mT zT SF sin(lambda) + SA ST),
// and the skate has no gyroscopic terms (S_R = S_F = 0): a0 is the same at every speed,
// g^2 det K0 > 0 (the product of the static roots +-s1, +-s2), so no root ever reaches 0.
TEST(linearCriticalSpeeds, TwoMassSkateHasNoCapsizeSpeed) {
  const ParameterSet& skate = test::test_bicycle("TmsBenchmark");
  const LinearModel model = linear_model(skate.values);
  const double g = skate.values.g;
  const double a0_at_0 = (g * model.K0).determinant();
  EXPECT_GT(a0_at_0, 0.0);
  for (double v : {1.0, 10.0, 100.0}) {
    const Eigen::Matrix2d K = g * model.K0 + v * v * model.K2;
    // The two products of the 2x2 determinant cancel their v^2 parts; each carries a
    // rounding of a few eps of its size.
    const double products = std::abs(K(0, 0) * K(1, 1)) + std::abs(K(0, 1) * K(1, 0));
    EXPECT_NEAR(K.determinant(), a0_at_0, 8.0 * std::numeric_limits<double>::epsilon() * products) << "v = " << v;
  }
  const CriticalSpeeds speeds = critical_speeds(model, g);
  EXPECT_FALSE(speeds.v_c.has_value()) << *speeds.v_c;
  EXPECT_TRUE(speeds.v_d.has_value());
  EXPECT_TRUE(speeds.v_w.has_value());
  // Above v_w the skate is stable at every speed searched (no capsize to end the range).
  ASSERT_TRUE(speeds.v_w.has_value());
  for (double v = *speeds.v_w * (1.0 + kBracket); v <= 100.0; v += 0.25)
    for (const Eigenpair& p : eigen_analysis(model, v, g).pairs)
      EXPECT_LT(p.value.real(), 0.0) << "v = " << v << ": " << p.value;
}

// Brent's method needs a sign change; without one (or with NaN at an end) it refuses in every
// build type instead of returning an end point as a "root".
TEST(linearCriticalSpeeds, BrentRefusesAnIntervalWithoutASignChange) {
  const auto parabola = [](double x) { return x * x + 1.0; };
  EXPECT_THROW(brent_root(parabola, -1.0, 1.0), ComputationError);
  const auto nan_at_end = [](double x) { return x < 1.0 ? -1.0 : std::nan(""); };
  EXPECT_THROW(brent_root(nan_at_end, 0.0, 1.0), ComputationError);
  // cos has its root pi/2 in [1, 2]. Brent stops when half the bracket is within
  // 2 eps |x| + the smallest normal, so the root lies within twice that, 4 eps |x| < 8 eps
  // here; cos near pi/2 (slope -1) is correct to far below that.
  const double root = brent_root([](double x) { return std::cos(x); }, 1.0, 2.0);
  EXPECT_NEAR(root, std::numbers::pi / 2, 4.0 * std::numeric_limits<double>::epsilon() * 2.0);
}

INSTANTIATE_TEST_SUITE_P(, linearCriticalSpeedsEveryBicycle, ::testing::ValuesIn(test::test_bicycles().loaded),
                         test::bicycle_name);

}  // namespace
}  // namespace whipple
