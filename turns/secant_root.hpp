// The secant method for the zero of a scalar function next to a start: the steer of a turn
// through upright (upright_branch.cpp) and a boundary point on its line (boundary_tracing.cpp).
#pragma once

#include <cmath>
#include <limits>
#include <optional>

namespace whipple::detail {

struct SecantOptions {
  double first_step;                                       ///< the first secant's width
  double reach = std::numeric_limits<double>::infinity();  ///< how far from x0 an iterate may go
  int max_iterations = 12;                                 ///< steps before it gives up
};

/// The zero of f next to x0 (f0 = f(x0)), the first secant over options.first_step: converged
/// when converged(step, x) holds for a step and the iterate x it reached, f evaluated last at
/// the root returned (so that whatever f keeps is the root's). nullopt where f is NaN, a secant
/// is flat, an iterate leaves options.reach of x0 or options.max_iterations steps pass.
template <class F, class Converged>
std::optional<double> secant_root(F&& f, double x0, double f0, const SecantOptions& options, Converged&& converged) {
  double x_prev = x0, f_prev = f0, x = x0 + options.first_step;
  double fx = f(x);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    if (std::isnan(fx)) return std::nullopt;
    if (fx == 0.0) return x;
    if (fx == f_prev) return std::nullopt;
    const double step = fx * (x - x_prev) / (fx - f_prev);
    x_prev = x, f_prev = fx, x -= step;
    if (!(std::abs(x - x0) <= options.reach)) return std::nullopt;
    fx = f(x);
    if (converged(step, x)) return std::isnan(fx) ? std::nullopt : std::optional<double>(x);
  }
  return std::nullopt;
}

}  // namespace whipple::detail
