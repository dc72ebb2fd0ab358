// Layout of the DAE unknowns y = (q[8], u[8]) of the index-1 form that IDA integrates
// (dae_residual.hpp, docs/nonlinear-model.md).
#pragma once

#include <Eigen/Core>

namespace whipple::dae {

inline constexpr int kQ = 0;      ///< first coordinate q (x_P, y_P, psi, phi, theta_B, delta, theta_R, theta_F)
inline constexpr int kU = 8;      ///< first rate u = dq/dt
inline constexpr int kSize = 16;  ///< number of unknowns

template <class T>
using Vector = Eigen::Matrix<T, kSize, 1>;

}  // namespace whipple::dae
