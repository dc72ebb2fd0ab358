// The period of the lean oscillation of a simulated run, read off as from Figure 4.
#pragma once

#include <vector>

#include "whipple/simulation/trajectory.hpp"

namespace whipple::validation {

/// Times t >= t_from where the lean rate phi_dot crosses zero upwards, each the root of the
/// cubic Hermite interpolant of (phi_dot, phi_ddot) between two samples (error O(h^4): at
/// h = 0.01 s far below the digits compared), found by Brent's method.
std::vector<double> lean_rate_upcrossings(const Trajectory& trajectory, double t_from);

/// The mean period of those up-crossings: their span over their count - 1 [s].
/// @throws ComputationError with fewer than two (no period can be read off).
double lean_rate_period(const Trajectory& trajectory, double t_from);

}  // namespace whipple::validation
