// Whether two samples of a function bracket a zero, shared by the tracers of the turns'
// curves (turn_families.cpp, boundary_tracing.cpp).
#pragma once

#include <cmath>

namespace whipple {

/// Both known (not NaN) and of opposite signs (0 counted as negative).
inline bool sign_change(double a, double b) { return !std::isnan(a) && !std::isnan(b) && (a > 0.0) != (b > 0.0); }

}  // namespace whipple
