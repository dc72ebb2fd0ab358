// A number as messages print it: 17 significant digits, so that the value can be read back
// exactly (std::to_string's six decimals would print 1e-9 as 0.000000).
#pragma once

#include <sstream>
#include <string>

namespace whipple {

inline std::string number_text(double value) {
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

}  // namespace whipple
