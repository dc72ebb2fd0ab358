// Typed errors of the nonlinear model: bad bicycles and impossible configurations.
#pragma once

#include <stdexcept>
#include <string>

namespace whipple {

/// A bicycle the nonlinear model cannot represent (e.g. a wheel of zero radius).
class NonlinearModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A lean / steer (or other input) for which no configuration with both wheels on the ground
/// exists; the message names the input that makes contact impossible.
class NoConfigurationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace whipple
