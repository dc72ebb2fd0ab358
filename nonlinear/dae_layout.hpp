// Layout of the DAE unknowns y = (q[8], u[8], lambda[5], mu[1]) of the stabilized index-2
// (Gear-Gupta-Leimkuhler) form, /work/nonlinear-design.md "DAE for IDA".
#pragma once

#include <Eigen/Core>

namespace whipple::dae {

inline constexpr int kQ = 0;        ///< first coordinate q (x_P, y_P, psi, phi, theta_B, delta, theta_R, theta_F)
inline constexpr int kU = 8;        ///< first speed u = dq/dt
inline constexpr int kLambda = 16;  ///< first contact-force multiplier (front z, rear x, rear y, front x, front y)
inline constexpr int kMu = 21;      ///< the GGL multiplier of the holonomic constraint
inline constexpr int kSize = 22;    ///< number of unknowns

template <class T>
using Vector = Eigen::Matrix<T, kSize, 1>;

}  // namespace whipple::dae
