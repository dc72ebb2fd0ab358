// Typed errors of the nonlinear model: bad bicycles and impossible configurations.
#pragma once

#include "whipple/common/error.hpp"

namespace whipple {

/// A bicycle the nonlinear model cannot represent (e.g. a wheel of zero radius).
class NonlinearModelError : public InputError {
 public:
  using InputError::InputError;
};

/// The bicycle whose mass matrix is singular on the motions the constraints allow.
inline NonlinearModelError singular_mass_error() {
  return NonlinearModelError(
      "the nonlinear model needs every motion that the constraints allow to carry kinetic energy: the mass "
      "matrix is singular on them for this bicycle");
}

/// A lean / steer (or other input) for which no configuration with both wheels on the ground
/// exists; the message names the input that makes contact impossible.
class NoConfigurationError : public InputError {
 public:
  using InputError::InputError;
};

}  // namespace whipple
