// The canonical form (5.3), M q'' + v C1 q' + [g K0 + v^2 K2] q = f, recovered from the
// numerical linearization of the nonlinear model (linearization.hpp) alone: M, C, K at each
// speed from A and B, then K0, K2 and C1 separated by a least-squares fit (Ceres) over
// several speeds and two values of g. The fit's residual is the check that the nonlinear
// model's linearization has exactly this dependence on v and g.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "whipple/core/parameters.hpp"
#include "whipple/nonlinear/linearization.hpp"

namespace whipple {

/// M q'' + C q' + K q = f at one speed and gravity.
struct CanonicalForm {
  Eigen::Matrix2d M;  ///< [kg m^2]
  Eigen::Matrix2d C;  ///< [kg m^2 / s]
  Eigen::Matrix2d K;  ///< [kg m^2 / s^2]
};

/// From x' = A x + B u with B = [0; M^-1] and A = [0 I; -M^-1 K, -M^-1 C]:
/// M = (B's lower half)^-1, K = -M A_21, C = -M A_22.
CanonicalForm canonical_form(const LateralStateSpace& state_space);

/// One linearization's canonical form, with its speed v [m/s] and gravity g [N/kg].
struct CanonicalSample {
  double v{};
  double g{};
  CanonicalForm form;
};

/// M, C1, K0, K2 with M(v, g) = M, C(v, g) = v C1, K(v, g) = g K0 + v^2 K2 fitted to samples.
struct FittedLinearModel {
  Eigen::Matrix2d M, C1, K0, K2;
  /// |residuals| / |data| over every entry of every sample's M, C and K (2-norms):
  /// round-off level when the dependence is exactly that of (5.3).
  double relative_residual{};
};

/// The least-squares fit (Ceres, dense QR).
/// @throws InputError unless the samples separate the four matrices: a nonzero speed (for
///   C1) and two distinct points (g, v^2) not on one line through the origin;
///   ComputationError if Ceres reports no usable solution (e.g. a sample that is not finite).
FittedLinearModel fit_linear_model(std::span<const CanonicalSample> samples);

/// The numerical linearization at several speeds, with the recovered (5.3).
struct NumericalLinearization {
  std::vector<double> speeds;                   ///< forward speeds v [m/s]
  std::vector<LateralStateSpace> state_spaces;  ///< A, B at each speed, the bicycle's g
  FittedLinearModel fit;                        ///< from these and a second value of g
  double max_coupling_to_ignorable{};           ///< largest over the speeds, see linearization.hpp
};

/// Linearizes the nonlinear model of `p` about upright straight running at each of
/// `speeds`, at the bicycle's g and at g + 9.81 N/kg (a second gravity separates g K0 from
/// v^2 K2 at any speeds, also for g = 0), and fits (5.3).
/// @throws InputError (as fit_linear_model) if no speed is nonzero; ComputationError as
///   fit_linear_model; NonlinearModelError as WhippleModel does
NumericalLinearization numerical_linearization(const BicycleParameters& p, std::span<const double> speeds,
                                               DifferentiationMethod method);

}  // namespace whipple
