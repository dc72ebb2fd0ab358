#include "whipple/common/csv.hpp"

#include <cmath>

#include "whipple/common/number_text.hpp"

namespace whipple {

std::string csv_number(double value) { return std::isnan(value) ? "nan" : format_exact(value); }

std::string csv_number(const std::optional<double>& value) { return value ? csv_number(*value) : ""; }

std::string csv_text(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

std::string csv_row(std::span<const std::string> cells) {
  std::string row;
  bool first = true;
  for (const std::string& cell : cells) {
    if (!first) row += ',';
    row += cell;
    first = false;
  }
  row += '\n';
  return row;
}

}  // namespace whipple
