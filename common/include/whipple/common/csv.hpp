// CSV as whipple writes it (the figures' data, `eigen --csv`, `simulate --csv`, a study's
// runs): numbers with every digit of a double, text quoted as RFC 4180 asks.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace whipple {

/// 17 significant digits (format_exact); NaN as "nan" whatever its sign bit.
std::string csv_number(double value);

/// csv_number, or an empty cell for an absent value.
std::string csv_number(const std::optional<double>& value);

/// `text` as one cell: quoted, its quotes doubled, where it holds a comma, a quote or a line
/// break (RFC 4180).
std::string csv_text(std::string_view text);

/// The cells joined by commas, with the line's end.
std::string csv_row(std::span<const std::string> cells);

}  // namespace whipple
