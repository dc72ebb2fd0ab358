#include "whipple/linear/characteristic_polynomial.hpp"

#include <Eigen/LU>  // determinant()

namespace whipple {
namespace {

// The mixed determinant X11 Y22 + X22 Y11 - X12 Y21 - X21 Y12: det(X + Y) - det X - det Y.
double mixed(const Eigen::Matrix2d& X, const Eigen::Matrix2d& Y) {
  return X(0, 0) * Y(1, 1) + X(1, 1) * Y(0, 0) - X(0, 1) * Y(1, 0) - X(1, 0) * Y(0, 1);
}

}  // namespace

CharacteristicPolynomial::CharacteristicPolynomial(const LinearModel& model, double g) {
  const Eigen::Matrix2d& M = model.M;
  const Eigen::Matrix2d& C = model.C1;
  const Eigen::Matrix2d G = g * model.K0;
  const Eigen::Matrix2d& K2 = model.K2;
  k_.a4 = M.determinant();                       // s^4
  k_.c3 = mixed(M, C);                           // v s^3
  k_.d2 = mixed(M, G);                           // s^2
  k_.e2 = mixed(M, K2) + C.determinant();        // v^2 s^2
  k_.d1 = mixed(C, G);                           // v s
  k_.e1 = mixed(C, K2);                          // v^3 s
  k_.d0 = G.determinant();                       // 1
  k_.e0 = mixed(G, K2);                          // v^2
  k_.f0 = K2.determinant();                      // v^4
}

QuarticCoefficients CharacteristicPolynomial::coefficients(double v) const {
  const double v2 = v * v;
  return {k_.d0 + v2 * (k_.e0 + v2 * k_.f0), v * (k_.d1 + v2 * k_.e1), k_.d2 + v2 * k_.e2, v * k_.c3, k_.a4};
}

QuarticCoefficients CharacteristicPolynomial::speed_derivatives(double v) const {
  const double v2 = v * v;
  return {v * (2.0 * k_.e0 + 4.0 * v2 * k_.f0), k_.d1 + 3.0 * v2 * k_.e1, 2.0 * v * k_.e2, k_.c3, 0.0};
}

}  // namespace whipple
