#include "whipple/common/check.hpp"

namespace whipple::internal {

void throw_check_failure(const char* condition, const std::string& message) {
  throw ComputationError(message + " (failed check: " + condition + ")");
}

}  // namespace whipple::internal
