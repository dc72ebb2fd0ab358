#include "speed_list.hpp"

#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/value_range.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace whipple::app {

double parse_number(std::string_view text, std::string_view what) {
  const std::optional<double> value = whipple::parse_number(text);
  if (!value || !std::isfinite(*value)) {
    throw UsageError(std::string(what) + ": '" + std::string(text) + "' is not a finite number");
  }
  return *value;
}

std::vector<double> parse_speed_range(std::string_view text) {
  try {
    return parse_value_range(text);
  } catch (const ValueRangeError& error) {
    throw UsageError(concat({"--speeds: ", error.what()}));
  }
}

std::vector<double> parse_speed_list(std::string_view text, std::string_view option) {
  try {
    return parse_value_list(text);
  } catch (const ValueRangeError& error) {
    throw UsageError(concat({option, ": ", error.what()}));
  }
}

}  // namespace whipple::app
