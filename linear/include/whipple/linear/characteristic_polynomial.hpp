// The characteristic polynomial (6.5) of the linearized model,
//   det(M s^2 + v C1 s + g K0 + v^2 K2) = a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0,
// with its coefficients as exact polynomials in v, so that the critical speeds can be found
// on smooth functions of v.
#pragma once

#include <array>

#include "whipple/linear/linear_model.hpp"

namespace whipple {

/// Coefficients a[0..4] of (6.5) at one speed, a[k] multiplying s^k.
using QuarticCoefficients = std::array<double, 5>;

/// The constants of the coefficients of (6.5) as polynomials in v (K = g K0 + v^2 K2):
///   a4 = det M,  a3 = v c3,  a2 = d2 + v^2 e2,  a1 = v (d1 + v^2 e1),
///   a0 = d0 + v^2 e0 + v^4 f0
/// (det(2x2 P) = P11 P22 - P12 P21 expanded in s and v).
struct SpeedPolynomials {
  double a4{};  ///< det M
  double c3{};  ///< a3 / v
  double d2{};  ///< a2 at v = 0
  double e2{};  ///< v^2 part of a2
  double d1{};  ///< a1 / v at v = 0
  double e1{};  ///< v^3 part of a1
  double d0{};  ///< a0 at v = 0: det(g K0)
  double e0{};  ///< v^2 part of a0
  double f0{};  ///< v^4 part of a0: det K2 (0 for (A 24), whose first column is 0)
};

/// The characteristic polynomial (6.5) of one model at one gravity g, at any speed.
class CharacteristicPolynomial {
 public:
  CharacteristicPolynomial(const LinearModel& model, double g);

  /// a[0..4] at speed v.
  QuarticCoefficients coefficients(double v) const;
  /// d a[k] / d v at speed v.
  QuarticCoefficients speed_derivatives(double v) const;

  /// The constants of the coefficients as polynomials in v.
  const SpeedPolynomials& speed_polynomials() const { return k_; }

 private:
  SpeedPolynomials k_;
};

}  // namespace whipple
