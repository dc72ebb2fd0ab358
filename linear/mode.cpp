#include "whipple/linear/mode.hpp"

namespace whipple {

std::string_view to_string(Mode mode) {
  switch (mode) {
    case Mode::weave:
      return "weave";
    case Mode::capsize:
      return "capsize";
    case Mode::castering:
      return "castering";
  }
  return "unknown";  // unreachable for a valid enumerator
}

}  // namespace whipple
