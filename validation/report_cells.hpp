// How the text and Markdown reports print one check's cells, so that both agree.
#pragma once

#include <optional>
#include <string>

namespace whipple::validation {

/// 15 significant digits (the paper prints 14 decimals); "-" for a value the paper does
/// not print; "NaN" for a value whipple could not compute.
std::string value_cell(std::optional<double> value);

/// One decimal: "13.8"; kExactDigits prints as "16 (exact)".
std::string digits_cell(double digits);

/// "PASS" or "FAIL".
std::string pass_cell(bool pass);

}  // namespace whipple::validation
