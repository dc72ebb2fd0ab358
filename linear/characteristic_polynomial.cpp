#include "whipple/linear/characteristic_polynomial.hpp"

namespace whipple {

QuarticCoefficients CharacteristicPolynomial::speed_derivatives(double v) const {
  const double v2 = v * v;
  return {v * (2.0 * k_.e0 + 4.0 * v2 * k_.f0), k_.d1 + 3.0 * v2 * k_.e1, 2.0 * v * k_.e2, k_.c3, 0.0};
}

}  // namespace whipple
