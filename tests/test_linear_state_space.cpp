// The state-space form x' = A(v, g) x + B u of (5.3) (whipple/linear/linear_model.hpp) for
// x = (phi, delta, phi', delta') and u = (T_phi, T_delta): A and B must turn back into
//   M q'' + v C1 q' + [g K0 + v^2 K2] q = f.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <limits>

#include "matrix_compare.hpp"
#include "reference_data.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple {
namespace {

class linearStateSpace : public ::testing::TestWithParam<ParameterSet> {};

TEST_P(linearStateSpace, AAndBAgreeWithEquation5_3) {
  const ParameterSet& bicycle = GetParam();
  const LinearModel model = linear_model(bicycle.values);
  const double g = bicycle.values.g;
  // A and B hold M^-1 times (5.3)'s terms; multiplying back by M rounds each entry by
  // about eps times the condition number of M times the size of the terms.
  const Eigen::Vector2d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(model.M).eigenvalues();
  const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * m(1) / m(0);

  const Eigen::Matrix<double, 4, 2> B = input_matrix(model);
  EXPECT_TRUE(test::matrices_near(Eigen::Matrix2d::Zero(), B.topRows<2>(), 0.0));
  EXPECT_TRUE(test::matrices_near(Eigen::Matrix2d::Identity(), model.M * B.bottomRows<2>(),
                                  tolerance));  // M q'' = f

  for (double v : {-7.5, -1.0, 0.0, 0.3, 4.6, 10.0, 30.0}) {
    SCOPED_TRACE("v = " + std::to_string(v));
    const Eigen::Matrix4d A = state_matrix(model, v, g);
    // d(phi, delta)/dt = (phi', delta'), exactly
    Eigen::Matrix<double, 2, 4> kinematics;
    kinematics << Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Identity();
    EXPECT_TRUE(test::matrices_near(kinematics, A.topRows<2>(), 0.0));
    // M q'' = -[g K0 + v^2 K2] q - v C1 q', compared in units of its largest entry
    Eigen::Matrix<double, 2, 4> terms;
    terms << -(g * model.K0 + v * v * model.K2), -v * model.C1;
    const double scale = terms.cwiseAbs().maxCoeff();
    EXPECT_TRUE(test::matrices_near(terms / scale, model.M * A.bottomRows<2>() / scale, tolerance));
  }
}

INSTANTIATE_TEST_SUITE_P(, linearStateSpace, ::testing::ValuesIn(test::test_bicycles().loaded), test::bicycle_name);

}  // namespace
}  // namespace whipple
