#include "report_cells.hpp"

#include <cmath>
#include <cstdio>

#include "whipple/validation/report.hpp"

namespace whipple::validation {

std::string value_cell(std::optional<double> value) {
  if (!value) return "-";
  if (std::isnan(*value)) return "NaN";
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", *value);
  return text;
}

std::string digits_cell(double digits) {
  if (digits >= kExactDigits) return "16 (exact)";
  char text[16];
  std::snprintf(text, sizeof text, "%.1f", digits);
  return text;
}

std::string pass_cell(bool pass) { return pass ? "PASS" : "FAIL"; }

}  // namespace whipple::validation
