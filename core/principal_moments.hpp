// The principal moments of the model's inertia tensors and the triangle inequality of the
// caption of Table 1, one definition for validate() and inertia_violations()
// (whipple/core/validate_parameters.hpp).
#pragma once

#include <array>

namespace whipple::detail {

/// A rigid body's tensor [[xx, 0, xz], [0, yy, 0], [xz, 0, zz]] (3.1) in principal moments.
struct PrincipalMoments {
  std::array<double, 3> sorted;  ///< ascending: yy and the xz block's mean -/+ radius
  /// The rounding allowed on a boundary: 8 ulps of the tensor's largest entry (zero for the
  /// zero tensor, which passes exactly).
  double tolerance;

  /// The largest moment exceeds the sum of the other two by more than the rounding.
  bool breaks_triangle() const { return sorted[2] > sorted[0] + sorted[1] + tolerance; }
};

PrincipalMoments principal_moments(double xx, double yy, double zz, double xz);

/// A wheel's tensor is diag(Ixx, Iyy, Ixx) (A 6): its triangle inequality is Iyy <= 2 Ixx
/// (Ixx <= Ixx + Iyy is Iyy >= 0). Doubling is exact in binary floating point, so the planar
/// wheel Iyy = 2 Ixx passes exactly with no tolerance.
inline bool wheel_breaks_triangle(double Ixx, double Iyy) { return Iyy > 2.0 * Ixx; }

}  // namespace whipple::detail
