#include "whipple/linear/linear_model.hpp"

#include <Eigen/LU>  // inverse()

namespace whipple {

Eigen::Matrix4d state_matrix(const LinearModel& model, double v, double g) {
  const Eigen::Matrix2d M_inv = model.M.inverse();  // 2x2: closed-form inverse
  Eigen::Matrix4d A;
  A << Eigen::Matrix2d::Zero(), Eigen::Matrix2d::Identity(), -M_inv * (g * model.K0 + v * v * model.K2),
      -M_inv * (v * model.C1);  // (5.3)
  return A;
}

Eigen::Matrix<double, 4, 2> input_matrix(const LinearModel& model) {
  Eigen::Matrix<double, 4, 2> B;
  B << Eigen::Matrix2d::Zero(), model.M.inverse();  // (5.3), f = (T_phi, T_delta)
  return B;
}

}  // namespace whipple
