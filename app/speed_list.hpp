// Speed lists given on the command line.
#pragma once

#include <string_view>
#include <vector>

namespace whipple::app {

/// "START:STOP:STEP" -> START, START + STEP, ..., up to STOP inclusive (STOP is kept when the
/// range reaches it to within a millionth of a step, so 0:10:0.1 ends at exactly 10).
/// @throws UsageError for a malformed number, a zero step, a step pointing away from STOP,
/// or more than 10,000,001 speeds.
std::vector<double> parse_speed_range(std::string_view text);

/// "V1,V2,..." -> the values. @throws UsageError naming `option` for a malformed or empty entry.
std::vector<double> parse_speed_list(std::string_view text, std::string_view option = "--speeds");

/// One finite number, the whole of `text`, in the syntax of whipple::parse_number (the one
/// parameter files use). @throws UsageError naming `what`.
double parse_number(std::string_view text, std::string_view what);

}  // namespace whipple::app
