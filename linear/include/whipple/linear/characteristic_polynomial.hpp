// The characteristic polynomial (6.5) of the linearized model,
//   det(M s^2 + v C1 s + g K0 + v^2 K2) = a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0,
// with its coefficients as exact polynomials in v, so that the critical speeds can be found
// on smooth functions of v. Templated on the scalar as BasicLinearModel, so that the same
// expressions give the derivatives of the coefficients with respect to the parameters.
#pragma once

#include <array>

#include <Eigen/Core>

#include "whipple/linear/linear_model.hpp"

namespace whipple {

/// Coefficients a[0..4] of (6.5) at one speed, a[k] multiplying s^k.
template <class T>
using BasicQuarticCoefficients = std::array<T, 5>;
using QuarticCoefficients = BasicQuarticCoefficients<double>;

/// The constants of the coefficients of (6.5) as polynomials in v (K = g K0 + v^2 K2):
///   a4 = det M,  a3 = v c3,  a2 = d2 + v^2 e2,  a1 = v (d1 + v^2 e1),
///   a0 = d0 + v^2 e0 + v^4 f0
/// (det(2x2 P) = P11 P22 - P12 P21 expanded in s and v).
template <class T>
struct BasicSpeedPolynomials {
  T a4{};  ///< det M
  T c3{};  ///< a3 / v
  T d2{};  ///< a2 at v = 0
  T e2{};  ///< v^2 part of a2
  T d1{};  ///< a1 / v at v = 0
  T e1{};  ///< v^3 part of a1
  T d0{};  ///< a0 at v = 0: det(g K0)
  T e0{};  ///< v^2 part of a0
  T f0{};  ///< v^4 part of a0: det K2 (0 for (A 24), whose first column is 0)
};
using SpeedPolynomials = BasicSpeedPolynomials<double>;

namespace detail {
// det(2x2 X).
template <class T>
T det2(const Eigen::Matrix<T, 2, 2>& X) {
  return X(0, 0) * X(1, 1) - X(0, 1) * X(1, 0);
}
// The mixed determinant X11 Y22 + X22 Y11 - X12 Y21 - X21 Y12: det(X + Y) - det X - det Y.
template <class T>
T mixed(const Eigen::Matrix<T, 2, 2>& X, const Eigen::Matrix<T, 2, 2>& Y) {
  return X(0, 0) * Y(1, 1) + X(1, 1) * Y(0, 0) - X(0, 1) * Y(1, 0) - X(1, 0) * Y(0, 1);
}
}  // namespace detail

/// The speed polynomials of (6.5) for `model` at gravity g.
template <class T>
BasicSpeedPolynomials<T> speed_polynomials(const BasicLinearModel<T>& model, const T& g) {
  using detail::det2;
  using detail::mixed;
  const Eigen::Matrix<T, 2, 2> G = g * model.K0;
  BasicSpeedPolynomials<T> k;
  k.a4 = det2(model.M);                              // s^4
  k.c3 = mixed(model.M, model.C1);                   // v s^3
  k.d2 = mixed(model.M, G);                          // s^2
  k.e2 = mixed(model.M, model.K2) + det2(model.C1);  // v^2 s^2
  k.d1 = mixed(model.C1, G);                         // v s
  k.e1 = mixed(model.C1, model.K2);                  // v^3 s
  k.d0 = det2(G);                                    // 1
  k.e0 = mixed(G, model.K2);                         // v^2
  k.f0 = det2(model.K2);                             // v^4
  return k;
}

/// a[0..4] of (6.5) at speed v.
template <class T>
BasicQuarticCoefficients<T> quartic_coefficients(const BasicSpeedPolynomials<T>& k, const T& v) {
  const T v2 = v * v;
  return {k.d0 + v2 * (k.e0 + v2 * k.f0), v * (k.d1 + v2 * k.e1), k.d2 + v2 * k.e2, v * k.c3, k.a4};
}

/// The Hurwitz determinant a1 a2 a3 - a0 a3^2 - a1^2 a4 of (6.5) divided by v^2 (a1 and a3
/// are odd in v), so that it has no spurious zero at v = 0. Zero where a pair of roots is
/// +-i omega: the weave speed v_w is its root.
template <class T>
T hurwitz_over_v2(const BasicSpeedPolynomials<T>& k, const T& v) {
  const BasicQuarticCoefficients<T> a = quartic_coefficients(k, v);
  const T alpha3 = k.c3;                 // a3 / v
  const T alpha1 = k.d1 + v * v * k.e1;  // a1 / v
  return alpha1 * a[2] * alpha3 - a[0] * alpha3 * alpha3 - alpha1 * alpha1 * a[4];
}

/// The characteristic polynomial (6.5) of one model at one gravity g, at any speed.
class CharacteristicPolynomial {
 public:
  CharacteristicPolynomial(const LinearModel& model, double g) : k_(whipple::speed_polynomials(model, g)) {}

  /// a[0..4] at speed v.
  QuarticCoefficients coefficients(double v) const { return quartic_coefficients(k_, v); }
  /// d a[k] / d v at speed v.
  QuarticCoefficients speed_derivatives(double v) const;

  /// The constants of the coefficients as polynomials in v.
  const SpeedPolynomials& speed_polynomials() const { return k_; }

 private:
  SpeedPolynomials k_;
};

}  // namespace whipple
