// The sections on the numerical linearization of the nonlinear model: its M, C1,
// K0, K2 against Appendix A, and the eigenvalues of its A against Table 2 (benchmark) and
// Tables 3-4 (simplified), by finite differences and by automatic differentiation.
#pragma once

#include <vector>

#include "whipple/validation/paper_values.hpp"
#include "whipple/validation/report.hpp"

namespace whipple::validation {

/// The thresholds: exact derivatives (AD) leave only round-off, 12 digits; central
/// differences with Richardson extrapolation have an error of about eps^(4/5), amplified by
/// the recovery of M, C, K and the fit of (5.3): 8 digits.
inline constexpr double kAutomaticDigitsThreshold = 12.0;
inline constexpr double kFiniteDifferenceDigitsThreshold = 8.0;
/// The limits on the fit residual (relative) and on the coupling of the lateral
/// motion to the ignorable coordinates and the speed (dimensionless, section 4(c)).
inline constexpr double kFitResidualLimit = 1e-10;
inline constexpr double kCouplingLimit = 1e-10;

/// Four sections: {benchmark, simplified} x {finite differences, automatic differentiation},
/// linearized at the speeds of the paper's eigenvalue tables.
std::vector<Section> linearization_sections(const PaperValues& paper);

}  // namespace whipple::validation
