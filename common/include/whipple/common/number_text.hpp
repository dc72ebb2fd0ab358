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

/// `value` rounded to `decimals` (0 to 80) digits after the point, without trailing zeros ("0.25",
/// "-3", "0" for a value that rounds to zero of either sign): for data written to a resolution.
std::string format_fixed(double value, int decimals);

/// `value` rounded to `digits` significant digits, fixed or scientific as printf's %g chooses,
/// without trailing zeros ("1.5e-10", "4.6"): for readouts.
std::string format_significant(double value, int digits);

/// The double spelled by all of `token` (an optional leading '+' is allowed), correctly
/// rounded; std::nullopt unless the whole token is one number ("1.0x" is not).
std::optional<double> parse_number(std::string_view token);

/// Whether parse_number refused `token` because it spells a number whose magnitude no double
/// holds (above the largest, or nonzero below the smallest subnormal).
bool outside_double_range(std::string_view token);

}  // namespace whipple
