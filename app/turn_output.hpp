// What `whipple turn` and `whipple turns` share: the mapping of the turn library's refusals
// to the options that caused them, and complex numbers as text.
#pragma once

#include <complex>
#include <span>
#include <string_view>
#include <utility>

#include <string>
#include "whipple/turns/turn_search.hpp"

namespace whipple::app {

/// A library name of a quantity and the option that gives it: {"lean phi", "--lean"}.
using OptionName = std::pair<std::string_view, std::string_view>;

/// `error` as a UsageError "COMMAND --OPTION: message" when its message begins with the name
/// of one of `options` (the library names the quantity first), else "COMMAND: message".
[[noreturn]] void throw_usage_error(std::string_view command, const TurnRequestError& error,
                                    std::span<const OptionName> options);

/// "re + im i" or "re - im i", each part with text_number's 15 digits.
std::string complex_text(std::complex<double> z);

}  // namespace whipple::app
