// The iteration matrix IDA's Newton method factors, J = dF/dy + c_j dF/dy', by central
// differences of the residual: column j = (F(y + h e_j, y' + c_j h e_j) - F(y - h e_j,
// y' - c_j h e_j)) / 2h. Why not IDA's own difference quotients: their one-sided increment
// takes its sign from y'_j, so a mirrored state (lean, steer, yaw, y_P and their rates
// negated) gets a Jacobian that is not the mirror image of the original, and the two runs
// part at the level of the local error; central differences with h_j depending on |y_j| only
// are exactly mirror-symmetric (F is, to the last bit), and more accurate (O(h^2)).
// Forward-mode Jets would be exact too but cost over three times as much (docs/performance.md,
// "Settings chosen by measurement").
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

namespace whipple {

/// Writes J (n x n, column-major) at (t, y, y') for the residual F(t, y, y', r).
/// h_j = eps^(1/3) max(1, |y_j|): the step that balances the O(h^2) truncation against the
/// O(eps / h) rounding for a residual whose variables are of order 1 or larger (in SI units
/// the bicycle's are: metres, radians, forces of hundreds of newtons); F is linear in y' and
/// in the multipliers, where only rounding remains.
template <class Residual>
void central_difference_jacobian(const Residual& F, int n, double t, double cj, const double* y, const double* yp,
                                 double* J) {
  constexpr double kRelativeStep = 6.0555e-6;  // eps^(1/3), eps = 2^-52
  std::vector<double> y_step(y, y + n), yp_step(yp, yp + n), r_plus(n), r_minus(n);
  // The last columns first: the DAE's rates (dae_layout.hpp), whose differences leave q as the
  // residual IDA evaluated last at (y, y') left it, so DaeResidual keeps its terms of q for
  // them (each column is its own, so the order does not change J).
  for (int j = n - 1; j >= 0; --j) {
    const double h = kRelativeStep * std::max(1.0, std::abs(y[j]));
    y_step[j] = y[j] + h;
    yp_step[j] = yp[j] + cj * h;
    F(t, y_step.data(), yp_step.data(), r_plus.data());
    y_step[j] = y[j] - h;
    yp_step[j] = yp[j] - cj * h;
    F(t, y_step.data(), yp_step.data(), r_minus.data());
    y_step[j] = y[j];
    yp_step[j] = yp[j];
    // The actual distance between the two points, not 2h: y_j +- h is rounded.
    const double width = (y[j] + h) - (y[j] - h);
    for (int i = 0; i < n; ++i) J[j * n + i] = (r_plus[i] - r_minus[i]) / width;
  }
}

}  // namespace whipple
