#pragma once

#include <stdexcept>

namespace whipple::app {

/// A command-line value that parses but breaks a rule (a speed range with a zero step, ...).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace whipple::app
