// String building without `"literal" + std::string` chains, on which GCC 12 at -O3 raises
// false -Wrestrict / -Warray-bounds errors (GCC bug 105329).
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace whipple {

/// The parts, appended in order.
inline std::string concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view part : parts) out += part;
  return out;
}

}  // namespace whipple
