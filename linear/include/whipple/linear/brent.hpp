// Brent's method (R. P. Brent, "Algorithms for minimization without derivatives", 1973,
// ch. 4, the zeroin algorithm): a bracketed root of a continuous function, converged until
// the bracket is as narrow as the floating-point numbers allow.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "whipple/common/check.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {

/// A root of f in [a, b], where f(a) and f(b) differ in sign (or one is 0). Stops when the
/// bracket is within 2 eps |x| (plus the smallest normal) of the root, or f(x) = 0.
/// @throws ComputationError if [a, b] is no bracket: f(a) and f(b) of one sign, or NaN.
template <class F>
double brent_root(F&& f, double a, double b) {
  constexpr double eps = std::numeric_limits<double>::epsilon();
  double fa = f(a), fb = f(b);
  // Without a sign change zeroin converges to no root at all (it returns an end point).
  WHIPPLE_THROW_UNLESS(!std::isnan(fa) && !std::isnan(fb) && !(fa > 0.0 && fb > 0.0) && !(fa < 0.0 && fb < 0.0),
                       "brent_root: [" + format_exact(a) + ", " + format_exact(b) + "] is no bracket: f(a) = " +
                           format_exact(fa) + " and f(b) = " + format_exact(fb) + " must differ in sign");
  if (fa == 0.0) return a;
  if (fb == 0.0) return b;
  double c = a, fc = fa, d = b - a, e = d;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if ((fb > 0.0) == (fc > 0.0)) c = a, fc = fa, d = e = b - a;
    if (std::abs(fc) < std::abs(fb)) a = b, b = c, c = a, fa = fb, fb = fc, fc = fa;
    const double tol = 2.0 * eps * std::abs(b) + std::numeric_limits<double>::min();
    const double m = 0.5 * (c - b);
    if (std::abs(m) <= tol || fb == 0.0) return b;
    if (std::abs(e) < tol || std::abs(fa) <= std::abs(fb)) {
      d = e = m;  // bisection
    } else {
      double p, q, s = fb / fa;
      if (a == c) {  // secant
        p = 2.0 * m * s;
        q = 1.0 - s;
      } else {  // inverse quadratic interpolation
        const double r = fb / fc;
        q = fa / fc;
        p = s * (2.0 * m * q * (q - r) - (b - a) * (r - 1.0));
        q = (q - 1.0) * (r - 1.0) * (s - 1.0);
      }
      if (p > 0.0)
        q = -q;
      else
        p = -p;
      if (2.0 * p < std::min(3.0 * m * q - std::abs(tol * q), std::abs(e * q))) {
        e = d;
        d = p / q;
      } else {
        d = e = m;
      }
    }
    a = b;
    fa = fb;
    b += std::abs(d) > tol ? d : (m > 0.0 ? tol : -tol);
    fb = f(b);
  }
  return b;
}

}  // namespace whipple
