// The transfer functions of (5.3) (whipple/linear/transfer_function.hpp) against a direct
// complex solve of P(s) q = B u in the Laplace domain, their poles against the eigenvalues,
// and their polynomials' degrees and leading coefficients against M.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "reference_data.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/transfer_function.hpp"

namespace whipple {
namespace {

using Complex = std::complex<double>;

constexpr TorqueInput kInputs[] = {TorqueInput::T_phi, TorqueInput::T_delta};
constexpr ResponseOutput kOutputs[] = {ResponseOutput::phi, ResponseOutput::delta, ResponseOutput::phi_dot,
                                       ResponseOutput::delta_dot};
// Speeds below, through and above the self-stable range of the test bicycles, and reversed.
constexpr double kResponseSpeeds[] = {0.0, 1.0, 3.0, 5.0, 8.0, -2.0};

// 20 frequencies log-spaced over 0.1 .. 100 rad/s.
std::vector<double> frequencies() {
  std::vector<double> omega;
  for (int k = 0; k < 20; ++k) omega.push_back(0.1 * std::pow(1000.0, k / 19.0));
  return omega;
}

// H(i omega) by solving (s^2 M + s v C1 + g K0 + v^2 K2) x = B u (5.3) for u the unit input,
// times s for a rate.
Complex direct_response(const LinearModel& m, double v, double g, TorqueInput input, ResponseOutput output,
                        double omega) {
  const Complex s(0.0, omega);
  const Eigen::Matrix2cd P =
      (s * s) * m.M.cast<Complex>() + (s * v) * m.C1.cast<Complex>() + (g * m.K0 + v * v * m.K2).cast<Complex>();
  Eigen::Vector2cd u = Eigen::Vector2cd::Zero();
  u(input == TorqueInput::T_phi ? 0 : 1) = 1.0;
  const Eigen::Vector2cd x = P.partialPivLu().solve(u);
  const bool lean = output == ResponseOutput::phi || output == ResponseOutput::phi_dot;
  const bool rate = output == ResponseOutput::phi_dot || output == ResponseOutput::delta_dot;
  return (rate ? s : Complex(1.0)) * x(lean ? 0 : 1);
}

class linearTransferFunction : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(linearTransferFunction, ResponseEqualsTheDirectSolve) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  const std::vector<double> omega = frequencies();
  // 1e-12 relative: both are a handful of rounded products and one 2x2 solve or polynomial
  // division, each good to some eps times the conditioning of P(i omega), which away from a
  // pole on the imaginary axis is below 1e3 for these bicycles.
  constexpr double tolerance = 1e-12;
  for (double v : kResponseSpeeds) {
    for (TorqueInput input : kInputs) {
      for (ResponseOutput output : kOutputs) {
        SCOPED_TRACE("v = " + std::to_string(v) + ", " + std::string(to_string(input)) + " -> " +
                     std::string(to_string(output)));
        const TransferFunction h = transfer_function(model, v, g, input, output);
        const FrequencyResponse response = frequency_response(h, omega);
        ASSERT_EQ(response.magnitude_db.size(), omega.size());
        for (std::size_t k = 0; k < omega.size(); ++k) {
          const Complex expected = direct_response(model, v, g, input, output, omega[k]);
          const Complex H = evaluate_polynomial(h.numerator, Complex(0.0, omega[k])) /
                            evaluate_polynomial(h.denominator, Complex(0.0, omega[k]));
          EXPECT_LE(std::abs(H - expected), tolerance * std::abs(expected)) << "omega = " << omega[k];
          // dB and degrees of the same H: |d(20 log10 |H|)| = 20 / ln 10 |dH| / |H| and
          // |d arg H| <= |dH| / |H| rad.
          EXPECT_NEAR(response.magnitude_db[k], 20.0 * std::log10(std::abs(expected)), 9.0 * tolerance);
          const double wrapped =
              std::remainder(response.phase_deg[k] - std::arg(expected) * 180.0 / std::numbers::pi, 360.0);
          EXPECT_NEAR(wrapped, 0.0, 180.0 / std::numbers::pi * tolerance * 2.0);
          if (k > 0) {
            EXPECT_LE(std::abs(response.phase_deg[k] - response.phase_deg[k - 1]), 180.0);  // unwrapped
          }
        }
      }
    }
  }
}

TEST_P(linearTransferFunction, PolesAreTheEigenvaluesAndRootsOfTheDenominator) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  for (double v : kResponseSpeeds) {
    SCOPED_TRACE("v = " + std::to_string(v));
    const std::vector<Complex> poles = transfer_poles(model, v, g);
    const EigenAnalysis analysis = eigen_analysis(model, v, g);
    ASSERT_EQ(poles.size(), 4u);
    const TransferFunction h = transfer_function(model, v, g, TorqueInput::T_delta, ResponseOutput::phi);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(poles[k], analysis.pairs[k].value);  // the same computation: the same doubles
      // The pole is a root of the denominator to 1e-12 relative: the Newton step
      // D(p) / D'(p) that would move it onto the denominator's root is below 1e-12 |p|. The
      // pole comes from the state matrix and the coefficients from (6.5), each rounded.
      std::vector<double> derivative;
      for (std::size_t j = 0; j + 1 < h.denominator.size(); ++j)
        derivative.push_back(h.denominator[j] * static_cast<double>(h.denominator.size() - 1 - j));
      const Complex step = evaluate_polynomial(h.denominator, poles[k]) / evaluate_polynomial(derivative, poles[k]);
      EXPECT_LE(std::abs(step), 1e-12 * std::abs(poles[k])) << "pole " << poles[k];
    }
  }
}

TEST_P(linearTransferFunction, ZerosAreRootsOfTheNumerator) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  for (double v : kResponseSpeeds) {
    for (TorqueInput input : kInputs) {
      for (ResponseOutput output : kOutputs) {
        const TransferFunction h = transfer_function(model, v, bicycle.values.g, input, output);
        const std::vector<Complex> zeros = transfer_zeros(h);
        EXPECT_EQ(zeros.size(), h.numerator.size() - 1);
        for (const Complex& z : zeros) {
          // N(z) = 0 to rounding: 8 eps times the sum of the sizes of its terms.
          double scale = 0.0;
          for (std::size_t j = 0; j < h.numerator.size(); ++j)
            scale += std::abs(h.numerator[j]) * std::pow(std::abs(z), static_cast<double>(h.numerator.size() - 1 - j));
          EXPECT_LE(std::abs(evaluate_polynomial(h.numerator, z)), 8.0 * std::numeric_limits<double>::epsilon() * scale)
              << "v = " << v << ", " << to_string(input) << " -> " << to_string(output) << ", zero " << z;
        }
      }
    }
  }
}

TEST_P(linearTransferFunction, DegreesAndLeadingCoefficientsComeFromMAndTheInputColumn) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const Eigen::Matrix2d& M = model.M;
  // The s^2 part of adj P(s) is adj M = [M11, -M01; -M10, M00]; its column j is the input's.
  const Eigen::Matrix2d adjugate{{M(1, 1), -M(0, 1)}, {-M(1, 0), M(0, 0)}};
  for (double v : kResponseSpeeds) {
    for (TorqueInput input : kInputs) {
      for (ResponseOutput output : kOutputs) {
        const TransferFunction h = transfer_function(model, v, bicycle.values.g, input, output);
        const bool rate = output == ResponseOutput::phi_dot || output == ResponseOutput::delta_dot;
        const int i = (output == ResponseOutput::phi || output == ResponseOutput::phi_dot) ? 0 : 1;
        const int j = input == TorqueInput::T_phi ? 0 : 1;
        ASSERT_EQ(h.denominator.size(), 5u);                                 // degree 4, (6.5)
        EXPECT_EQ(h.denominator[0], M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0));  // det M, exactly: one rounding order
        ASSERT_EQ(h.numerator.size(), rate ? 4u : 3u);                       // degree 2, or 3 for a rate
        EXPECT_EQ(h.numerator[0], adjugate(i, j));                           // a copy of an entry: exact
        if (rate) {
          EXPECT_EQ(h.numerator.back(), 0.0);
        }  // s q: a zero at s = 0
      }
    }
  }
}

TEST_P(linearTransferFunction, UnwrappedPhaseDoesNotDependOnTheGrid) {
  // The unwrapped phase is the only result that depends on the frequency grid: the default
  // grid's 200 frequencies and a grid of 399 that holds each of them (every other point)
  // give the same phase at those frequencies, so the default grid resolves every turn.
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const std::vector<double> coarse = default_bode_frequencies();
  const std::vector<double> fine = log_spaced(coarse.front(), coarse.back(), 2 * coarse.size() - 1);
  for (double v : kResponseSpeeds) {
    for (TorqueInput input : kInputs) {
      for (ResponseOutput output : kOutputs) {
        const TransferFunction h = transfer_function(model, v, bicycle.values.g, input, output);
        const FrequencyResponse a = frequency_response(h, coarse);
        const FrequencyResponse b = frequency_response(h, fine);
        for (std::size_t k = 0; k < coarse.size(); ++k) {
          ASSERT_EQ(fine[2 * k], coarse[k]);  // k / 199 and 2k / 398: the same rounded quotient
          EXPECT_EQ(b.phase_deg[2 * k], a.phase_deg[k])
              << "v = " << v << ", " << to_string(input) << " -> " << to_string(output) << ", omega = " << coarse[k];
        }
      }
    }
  }
}

TEST(linearPolynomialRoots, DegreesAndZeroRoots) {
  // (s - 2)(s + 3) = s^2 + s - 6; s (s^2 + 2 s + 5) has roots 0, -1 +- 2i; all exact in binary.
  const std::vector<Complex> real = polynomial_roots(std::vector<double>{1.0, 1.0, -6.0});
  ASSERT_EQ(real.size(), 2u);
  EXPECT_EQ(real[0], Complex(-3.0, 0.0));
  EXPECT_EQ(real[1], Complex(2.0, 0.0));
  const std::vector<Complex> pair = polynomial_roots(std::vector<double>{1.0, 2.0, 5.0, 0.0});
  ASSERT_EQ(pair.size(), 3u);
  EXPECT_EQ(pair[0], Complex(0.0, 0.0));
  EXPECT_EQ(pair[1], Complex(-1.0, 2.0));
  EXPECT_EQ(pair[2], Complex(-1.0, -2.0));
  EXPECT_EQ(polynomial_roots(std::vector<double>{0.0, 2.0, -1.0}), std::vector<Complex>{Complex(0.5, 0.0)});
  EXPECT_THROW(polynomial_roots(std::vector<double>{1.0, 0.0, 0.0, 1.0}), ComputationError);
}

INSTANTIATE_TEST_SUITE_P(, linearTransferFunction, ::testing::ValuesIn(test::test_bicycles().loaded),
                         test::bicycle_name);

}  // namespace
}  // namespace whipple
