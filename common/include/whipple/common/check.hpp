// Checks that stay on in every build type. WHIPPLE_THROW_UNLESS is for conditions that input
// can reach (a solver's success, a bracket, a size read from a file); `assert` remains for
// internal invariants only (Drake's DRAKE_THROW_UNLESS beside DRAKE_ASSERT is the model).
#pragma once

#include <string>

#include "whipple/common/error.hpp"

namespace whipple::internal {

/// Throws ComputationError("<message> (failed check: <condition>)").
[[noreturn]] void throw_check_failure(const char* condition, const std::string& message);

}  // namespace whipple::internal

/// Throws whipple::ComputationError with `message` unless `condition` holds.
#define WHIPPLE_THROW_UNLESS(condition, message)                                       \
  do {                                                                                 \
    if (!(condition)) ::whipple::internal::throw_check_failure(#condition, (message)); \
  } while (false)
