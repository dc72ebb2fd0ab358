// Elementary rotations for the bicycle's coordinate chain (section 3(b), Figure 2), as matrices or
// applied to a frame's axes, templated on the scalar so that they compile for double and ceres::Jet.
// Convention: R maps components in the rotated frame to components in the parent frame.
#pragma once

#include <Eigen/Core>

namespace whipple {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// R_z M with R_z = [c -s 0; s c 0; 0 0 1]: M's components turned by an angle (given as
/// cosine, sine) about the parent's z axis (yaw). Only M's first two rows mix, so the product
/// is formed without R_z's zeros.
template <class T>
Matrix3<T> rotation_z_times(const T& c, const T& s, const Matrix3<T>& M) {
  Matrix3<T> R;
  R.row(0) = c * M.row(0) - s * M.row(1);
  R.row(1) = s * M.row(0) + c * M.row(1);
  R.row(2) = M.row(2);
  return R;
}

/// Rotation about the parent's x axis (lean).
template <class T>
Matrix3<T> rotation_x(const T& c, const T& s) {
  Matrix3<T> R;
  R << T(1.0), T(0.0), T(0.0), T(0.0), c, -s, T(0.0), s, c;
  return R;
}

/// M R_y with R_y = [c 0 s; 0 1 0; -s 0 c]: a frame with axes M turned about its own y axis
/// (pitch). Only M's first and last columns mix.
template <class T>
Matrix3<T> times_rotation_y(const Matrix3<T>& M, const T& c, const T& s) {
  Matrix3<T> R;
  R.col(0) = c * M.col(0) - s * M.col(2);
  R.col(1) = M.col(1);
  R.col(2) = s * M.col(0) + c * M.col(2);
  return R;
}

/// Rotation about a fixed unit axis e (Rodrigues): cos I + sin [e]x + (1 - cos) e e^T, from
/// the precomputed e e^T and [e]x.
template <class T>
Matrix3<T> rotation_about_axis(const T& c, const T& s, const Eigen::Matrix3d& e_eT, const Eigen::Matrix3d& e_cross) {
  return c * Matrix3<T>::Identity() + s * e_cross.template cast<T>() + (T(1.0) - c) * e_eT.template cast<T>();
}

}  // namespace whipple
