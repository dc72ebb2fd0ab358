// Evenly spaced values written START:STOP:STEP, the one spelling of a range for study
// descriptions (grid axes, vary.values, boundary.speeds) and the command line (--speeds).
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "whipple/common/error.hpp"

namespace whipple {

/// A range that cannot be expanded. The message is the reason alone; callers prefix it with
/// what they were reading ("study.json: grid.speed: ", "--speeds: ").
class ValueRangeError : public InputError {
 public:
  using InputError::InputError;
};

/// The most values one range may give: 0:10:1e-6 and no more, to bound memory and run time.
inline constexpr std::size_t kMaxRangeValues = 10'000'001;

/// "START:STOP:STEP" -> START, START + STEP, ..., up to STOP inclusive (STOP is kept when the
/// range reaches it to within a millionth of a step, so 0:10:0.1 ends at exactly 10). The
/// numbers are in the syntax of whipple::parse_number (that of parameter files), without spaces.
/// @throws ValueRangeError for text not of three ':'-separated parts, a part that is not a
///   finite number, a zero step or one pointing away from STOP, more than kMaxRangeValues
///   values, or values beyond the range of a double.
std::vector<double> parse_value_range(std::string_view text);

/// "V1,V2,..." -> the values, in the syntax of whipple::parse_number.
/// @throws ValueRangeError for an entry that is empty or not a finite number.
std::vector<double> parse_value_list(std::string_view text);

}  // namespace whipple
