// The mode shapes of the linearized model (5.3): each eigenvector's (phi, delta) part scaled
// to lean phi = 1, so that its steer is the complex ratio delta / phi, with its magnitude and
// its phase relative to the lean (section 6(b) of Meijaard et al. 2007 describes the modes).
#pragma once

#include <array>
#include <complex>

#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {

/// One eigenvalue's mode shape: q = (1, steer) e^(lambda t) solves (5.3) with f = 0.
struct ModeShape {
  std::complex<double> value;  ///< eigenvalue lambda [1/s]
  Mode mode{};                 ///< the mode lambda belongs to
  std::complex<double> steer;  ///< delta / phi of the eigenvector [rad/rad]
  double steer_magnitude{};    ///< |delta / phi|
  double steer_phase_deg{};    ///< arg(delta / phi) in (-180, 180]: steer's lead on lean [deg]
};

/// The four mode shapes at one speed, in the slot order of `analysis`.
/// @throws ComputationError for an eigenvector with no lean (phi = 0), which cannot be
///   scaled to phi = 1.
std::array<ModeShape, 4> mode_shapes(const EigenAnalysis& analysis);

}  // namespace whipple
