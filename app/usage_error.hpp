#pragma once

#include "whipple/common/error.hpp"

namespace whipple::app {

/// A command-line value that parses but breaks a rule (a speed range with a zero step, ...).
struct UsageError : InputError {
  using InputError::InputError;
};

}  // namespace whipple::app
