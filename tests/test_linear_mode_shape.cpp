// The mode shapes (whipple/linear/mode_shape.hpp): q = (1, delta / phi) solves
// (lambda^2 M + lambda v C1 + g K0 + v^2 K2) q = 0 of (5.3), and magnitude and phase are
// those of the steer phasor.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "reference_data.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/mode_shape.hpp"

namespace whipple {
namespace {

using Complex = std::complex<double>;

class linearModeShape : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(linearModeShape, ShapesSolveTheCharacteristicEquation) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel m = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  // Speeds below and above v_d, through the self-stable range, and reversed.
  for (double v : {0.0, 0.5, 2.0, 4.6, 6.0, 10.0, -3.0}) {
    SCOPED_TRACE("v = " + std::to_string(v));
    const EigenAnalysis analysis = eigen_analysis(m, v, g);
    const std::array<ModeShape, 4> shapes = mode_shapes(analysis);
    for (std::size_t k = 0; k < 4; ++k) {
      const ModeShape& s = shapes[k];
      EXPECT_EQ(s.value, analysis.pairs[k].value);
      EXPECT_EQ(s.mode, analysis.pairs[k].mode);
      const Complex l = s.value;
      const Eigen::Matrix2cd M = m.M.cast<Complex>(), C = (v * m.C1).cast<Complex>(),
                             K = (g * m.K0 + v * v * m.K2).cast<Complex>();
      const Eigen::Vector2cd q(1.0, s.steer);  // phi = 1
      const Eigen::Vector2cd residual = (l * l) * (M * q) + l * (C * q) + K * q;
      // 1e-12 relative to the size of the three terms: lambda is converged to about eps
      // times the roots' conditioning, and the residual of a null vector of P(lambda) is
      // that error times |dP/ds| |q|, with the terms' rounding of a few eps.
      const double scale = std::norm(l) * (M * q).norm() + std::abs(l) * (C * q).norm() + (K * q).norm();
      EXPECT_LE(residual.norm(), 1e-12 * scale) << "slot " << k << ", lambda " << l;
      // Magnitude and phase are the polar form of the steer phasor, to the rounding of abs/arg.
      EXPECT_NEAR(s.steer_magnitude, std::abs(s.steer), 4e-16 * std::abs(s.steer));
      EXPECT_NEAR(s.steer_phase_deg, std::arg(s.steer) * 180.0 / std::numbers::pi, 1e-13);
      EXPECT_GT(s.steer_phase_deg, -180.0);
      EXPECT_LE(s.steer_phase_deg, 180.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(, linearModeShape, ::testing::ValuesIn(test::test_bicycles().loaded), test::bicycle_name);

}  // namespace
}  // namespace whipple
