// Numbers as text, the same way in every reader and writer of parameters.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace whipple {

/// `value` with 17 significant digits (max_digits10): reading it back gives the same double.
std::string format_exact(double value);

/// `value` in its shortest form that reads back exactly, for messages.
std::string format_short(double value);

/// The double spelled by all of `token` (an optional leading '+' is allowed), correctly
/// rounded; std::nullopt unless the whole token is one number ("1.0x" is not).
std::optional<double> parse_number(std::string_view token);

/// Whether parse_number refused `token` because it spells a number whose magnitude no double
/// holds (above the largest, or nonzero below the smallest subnormal).
bool outside_double_range(std::string_view token);

}  // namespace whipple
