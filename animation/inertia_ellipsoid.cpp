#include "whipple/animation/inertia_ellipsoid.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace whipple::animation {

Ellipsoid inertia_ellipsoid(const Eigen::Matrix3d& inertia, double mass, const Eigen::Vector3d& centre) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(inertia);
  Ellipsoid out{centre, principal.eigenvectors(), Eigen::Vector3d::Zero()};
  if (out.axes.determinant() < 0) out.axes.col(2) = -out.axes.col(2);
  const Eigen::Vector3d& moments = principal.eigenvalues();
  const double trace = moments.sum();
  if (mass > 0) {
    for (int i = 0; i < 3; ++i)  // a_i^2 = 5 (I_j + I_k - I_i) / (2 m) = 5 (tr I - 2 I_i) / (2 m)
      out.semi_axes[i] = std::sqrt(std::max(0.0, 5.0 * (trace - 2.0 * moments[i]) / (2.0 * mass)));
  }
  return out;
}

}  // namespace whipple::animation
