// Elementary rotation matrices for the bicycle's coordinate chain (section 3(b), Figure 2),
// templated on the scalar so that they compile for double and ceres::Jet.
// Convention: R maps components in the rotated frame to components in the parent frame.
#pragma once

#include <Eigen/Core>

namespace whipple {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

/// Rotation by an angle (given as cosine, sine) about the parent's z axis (yaw).
template <class T>
Matrix3<T> rotation_z(const T& c, const T& s) {
  Matrix3<T> R;
  R << c, -s, T(0.0), s, c, T(0.0), T(0.0), T(0.0), T(1.0);
  return R;
}

/// Rotation about the parent's x axis (lean).
template <class T>
Matrix3<T> rotation_x(const T& c, const T& s) {
  Matrix3<T> R;
  R << T(1.0), T(0.0), T(0.0), T(0.0), c, -s, T(0.0), s, c;
  return R;
}

/// Rotation about the parent's y axis (pitch).
template <class T>
Matrix3<T> rotation_y(const T& c, const T& s) {
  Matrix3<T> R;
  R << c, T(0.0), s, T(0.0), T(1.0), T(0.0), -s, T(0.0), c;
  return R;
}

/// Rotation about a fixed unit axis e (Rodrigues): cos I + sin [e]x + (1 - cos) e e^T, from
/// the precomputed e e^T and [e]x.
template <class T>
Matrix3<T> rotation_about_axis(const T& c, const T& s, const Eigen::Matrix3d& e_eT,
                               const Eigen::Matrix3d& e_cross) {
  return c * Matrix3<T>::Identity() + s * e_cross.template cast<T>() +
         (T(1.0) - c) * e_eT.template cast<T>();
}

}  // namespace whipple
