// Eigenvalues of (6.5) with their slots and modes (whipple/linear/eigen_analysis.hpp) against the
// paper's tables: Table 2(b)(c) for the benchmark, Tables 3 and 4 for the simplified
// benchmark; and the time-reversal symmetry (v, lambda) -> (-v, -lambda) of section 6(b).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "matrix_compare.hpp"
#include "reference_data.hpp"
#include "whipple/common/error.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/characteristic_polynomial.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {
namespace {

using test::kPrintedTolerance;  // 13 digits, the required threshold: reason in reference_data.hpp
using test::scaled_error;

// The documented slots at v >= 0 (EigenAnalysis): 0, 1 the weave pair (Im > 0 first) or,
// below v_d, the falling members of the capsize and castering pendulum pairs; 2 capsize;
// 3 castering.
constexpr int kWeave = 0, kFallingCapsize = 0, kFallingCastering = 1, kCapsize = 2, kCastering = 3;

void expect_real_root(const EigenAnalysis& e, int slot, Mode mode, double printed, test::DigitsReport& digits) {
  const Eigenpair& pair = e.pairs[slot];
  SCOPED_TRACE("slot " + std::to_string(slot));
  EXPECT_EQ(pair.mode, mode) << to_string(pair.mode);
  EXPECT_EQ(pair.value.imag(), 0.0);  // roots() returns real roots with Im exactly 0
  EXPECT_LE(scaled_error(printed, pair.value.real()), kPrintedTolerance)
      << "printed " << printed << ", computed " << pair.value.real();
  digits.add(printed, pair.value.real());
}

// Runs check(row, eigen-analysis at row.v, digits) on every row of `table`, then reports
// the fewest digits under `label`.
template <class Check>
void check_rows(const ParameterSet& bicycle, const validation::PaperEigenvalueTable& table, const std::string& label,
                Check&& check) {
  SCOPED_TRACE(table.weave_source + "; " + table.real_source);
  const LinearModel model = linear_model(bicycle.values);
  test::DigitsReport digits(label);
  for (const validation::PaperEigenvalueRow& row : table.rows) {
    SCOPED_TRACE("v = " + std::to_string(row.v));
    check(row, eigen_analysis(model, row.v, bicycle.values.g), digits);
  }
  digits.report();
}

// Table 2(b) or Table 3: the weave pair at each printed speed; "–" means no weave.
void expect_weave_table(const ParameterSet& bicycle, const std::string& weave_file, const std::string& real_file) {
  const auto check = [](const validation::PaperEigenvalueRow& row, const EigenAnalysis& e, test::DigitsReport& digits) {
    const auto weave =
        std::count_if(e.pairs.begin(), e.pairs.end(), [](const Eigenpair& p) { return p.mode == Mode::weave; });
    if (!row.weave) {
      EXPECT_EQ(weave, 0);
      return;
    }
    ASSERT_EQ(weave, 2);
    const std::complex<double> upper = e.pairs[kWeave].value;
    EXPECT_EQ(e.pairs[kWeave].mode, Mode::weave);
    EXPECT_EQ(e.pairs[kWeave + 1].value, std::conj(upper));  // exact conjugate pair
    EXPECT_LE(scaled_error(row.weave->real(), upper.real()), kPrintedTolerance)
        << "Re: printed " << row.weave->real() << ", computed " << upper.real();
    EXPECT_LE(scaled_error(row.weave->imag(), upper.imag()), kPrintedTolerance)
        << "Im: printed " << row.weave->imag() << ", computed " << upper.imag();
    digits.add(row.weave->real(), upper.real());
    digits.add(row.weave->imag(), upper.imag());
  };
  check_rows(bicycle, test::reference_eigenvalue_table(weave_file, real_file), weave_file, check);
}

// Table 2(c) or Table 4: capsize and castering at each printed speed. A "± x" row holds
// pendulum pairs: each stable member in the capsize (castering) slot, the falling one in
// the slot that later joins the weave.
void expect_real_table(const ParameterSet& bicycle, const std::string& weave_file, const std::string& real_file) {
  const auto check = [](const validation::PaperEigenvalueRow& row, const EigenAnalysis& e, test::DigitsReport& digits) {
    if (row.plus_minus) {
      expect_real_root(e, kCapsize, Mode::capsize, -row.capsize, digits);
      expect_real_root(e, kFallingCapsize, Mode::capsize, row.capsize, digits);
      expect_real_root(e, kCastering, Mode::castering, -row.castering, digits);
      expect_real_root(e, kFallingCastering, Mode::castering, row.castering, digits);
    } else {
      expect_real_root(e, kCapsize, Mode::capsize, row.capsize, digits);
      expect_real_root(e, kCastering, Mode::castering, row.castering, digits);
    }
  };
  check_rows(bicycle, test::reference_eigenvalue_table(weave_file, real_file), real_file, check);
}

TEST(linearEigenvalues, BenchmarkWeaveTable2b) {
  expect_weave_table(benchmark_bicycle(), "benchmark_table2b.json", "benchmark_table2c.json");
}

TEST(linearEigenvalues, BenchmarkCapsizeCasteringTable2c) {
  expect_real_table(benchmark_bicycle(), "benchmark_table2b.json", "benchmark_table2c.json");
}

TEST(linearEigenvalues, SimplifiedWeaveTable3) {
  expect_weave_table(simplified_benchmark_bicycle(), "simplified_table3.json", "simplified_table4.json");
}

TEST(linearEigenvalues, SimplifiedCapsizeCasteringTable4) {
  expect_real_table(simplified_benchmark_bicycle(), "simplified_table3.json", "simplified_table4.json");
}

TEST(linearEigenvalues, BenchmarkPendulumPairsTable2a) {
  const validation::PaperCharacteristicValues printed = test::reference_characteristic_values("benchmark_table2a.json");
  SCOPED_TRACE(printed.source);
  const ParameterSet bicycle = benchmark_bicycle();
  const EigenAnalysis e = eigen_analysis(linear_model(bicycle.values), 0.0, bicycle.values.g);
  test::DigitsReport digits("benchmark_table2a.json lambda_s1, lambda_s2");
  expect_real_root(e, kFallingCapsize, Mode::capsize, printed.lambda_s1, digits);
  expect_real_root(e, kCapsize, Mode::capsize, -printed.lambda_s1, digits);
  expect_real_root(e, kFallingCastering, Mode::castering, printed.lambda_s2, digits);
  expect_real_root(e, kCastering, Mode::castering, -printed.lambda_s2, digits);
  digits.report();
}

// Section 6(b): if (v, lambda) solves (6.5), so does (-v, -lambda). eigen_analysis at -v
// mirrors the slots (slot k at -v holds minus slot k+2 mod 4 at v, with the same mode).
// The two sides come from different (similar) state matrices, A(-v) = -S A(v) S with
// S = diag(1, 1, -1, -1), so they agree only to rounding: the Schur iteration and the
// Newton polish leave each root within a few ulp of the eigenvalue scale max|lambda|.
// 64 eps covers that with margin (measured: see the printed digits). Speeds on a 0.05 m/s
// grid stay at least 0.015 m/s from v_d, where the double root would amplify the rounding
// to sqrt(eps).
TEST(linearEigenvalues, NegativeSpeedGivesNegatedEigenvalues) {
  constexpr double kTolerance = 64.0 * std::numeric_limits<double>::epsilon();
  for (const ParameterSet& bicycle : test::test_bicycles().loaded) {
    SCOPED_TRACE(bicycle.name);
    const LinearModel model = linear_model(bicycle.values);
    double worst = 0.0;
    for (int i = 1; i <= 200; ++i) {
      const double v = 0.05 * i;
      const EigenAnalysis forward = eigen_analysis(model, v, bicycle.values.g);
      const EigenAnalysis backward = eigen_analysis(model, -v, bicycle.values.g);
      double scale = 0.0;
      for (const Eigenpair& p : forward.pairs) scale = std::max(scale, std::abs(p.value));
      for (int k = 0; k < 4; ++k) {
        const Eigenpair& f = forward.pairs[k];
        const Eigenpair& b = backward.pairs[(k + 2) % 4];
        const double error = std::abs(b.value + f.value) / scale;
        worst = std::max(worst, error);
        EXPECT_LE(error, kTolerance) << "v = " << v << ", slot " << k << ": " << f.value << " at v, " << b.value
                                     << " at -v";
        EXPECT_EQ(b.mode, f.mode) << "v = " << v << ", slot " << k;
      }
    }
    std::cout << "symmetry " << bicycle.name
              << ": worst |lambda(-v) + lambda(v)| / max|lambda| = " << worst / std::numeric_limits<double>::epsilon()
              << " eps\n";
  }
}

// At exactly v_d the weave forms from a double real root lambda_d; the Schur iteration gives
// it as a near-real pair or two near-equal reals, and the polish must keep the set of roots
// (real ones and exact conjugate pairs): two roots at lambda_d, the other two those of the
// quartic (6.5) deflated by (s - lambda_d)^2.
TEST(linearEigenvalues, AtExactlyVdTheDoubleRootIsKept) {
  for (const ParameterSet& bicycle : test::test_bicycles().loaded) {
    const LinearModel model = linear_model(bicycle.values);
    const CriticalSpeeds speeds = critical_speeds(model, bicycle.values.g);
    if (!speeds.v_d) continue;
    const double v = *speeds.v_d, s = *speeds.lambda_d;
    const QuarticCoefficients a = CharacteristicPolynomial(model, bicycle.values.g).coefficients(v);
    // a4 s^4 + ... = (s - s_d)^2 (a4 s^2 + b s + c): match the s^3 and s^2 coefficients.
    const double b = a[3] + 2.0 * s * a[4];
    const double c = a[2] + 2.0 * s * b - s * s * a[4];
    const std::complex<double> root = std::sqrt(std::complex<double>(b * b - 4.0 * a[4] * c));
    const std::complex<double> others[2] = {(-b + root) / (2.0 * a[4]), (-b - root) / (2.0 * a[4])};
    const EigenAnalysis e = eigen_analysis(model, v, bicycle.values.g);
    int near_double = 0;
    double scale = 0.0;
    for (const Eigenpair& pair : e.pairs) scale = std::max(scale, std::abs(pair.value));
    for (const Eigenpair& pair : e.pairs) {
      // A double root moves by sqrt(rounding): ~1e-8 of the roots' scale; 1e-6 allows for
      // the conditioning of a real bicycle's quartic.
      if (std::abs(pair.value - s) <= 1e-6 * scale) {
        ++near_double;
        continue;
      }
      // The simple roots: to ~1e-12 of the scale, here 1e-9 (the deflation divides by a4).
      const double distance = std::min(std::abs(pair.value - others[0]), std::abs(pair.value - others[1]));
      EXPECT_LE(distance, 1e-9 * scale) << bicycle.name << ": " << pair.value;
    }
    EXPECT_EQ(near_double, 2) << bicycle.name << " at v_d = " << v;
  }
}

// Eigen's solver does not converge on a state matrix with NaN entries; in every build type
// that is a whipple computation error, not NaN eigenvalues classified as modes.
TEST(linearEigenvalues, NonFiniteInputIsAComputationError) {
  const LinearModel model = linear_model(benchmark_bicycle().values);
  const double g = benchmark_bicycle().values.g;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(eigen_analysis(model, nan, g), ComputationError);
  LinearModel broken = model;
  broken.K0(0, 1) = nan;
  try {
    eigen_analysis(broken, 1.0, g);
    ADD_FAILURE() << "eigen_analysis of a NaN matrix returned";
  } catch (const Error& error) {
    EXPECT_EQ(error.kind(), ErrorKind::computation);
    EXPECT_NE(std::string(error.what()).find("v = 1 m/s"), std::string::npos) << error.what();
  }
  const std::vector<double> speeds = {1.0, nan};
  EXPECT_THROW(eigen_sweep(model, speeds, g), ComputationError);
}

}  // namespace
}  // namespace whipple
