#include "whipple/common/value_range.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {

namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

double finite_number(std::string_view text, std::string_view what) {
  const std::optional<double> value = parse_number(text);
  if (!value || !std::isfinite(*value)) throw ValueRangeError(concat({what, " '", text, "' is not a finite number"}));
  return *value;
}

}  // namespace

std::vector<double> parse_value_range(std::string_view text) {
  const auto parts = split(text, ':');
  if (parts.size() != 3) throw ValueRangeError(concat({"'", text, "' is not of the form START:STOP:STEP"}));
  const double start = finite_number(parts[0], "START");
  const double stop = finite_number(parts[1], "STOP");
  const double step = finite_number(parts[2], "STEP");
  // Signs compared, not the product (stop - start) * step, which can underflow to zero.
  if (step == 0.0 || (stop > start && step < 0.0) || (stop < start && step > 0.0))
    throw ValueRangeError(concat({"the step ", parts[2], " does not lead from ", parts[0], " to ", parts[1]}));
  // At least 0 by the sign test; +inf when stop - start overflows or the step is tiny.
  const double intervals = (stop - start) / step;
  if (!(intervals + 1 <= static_cast<double>(kMaxRangeValues)))
    throw ValueRangeError(concat({"'", text, "' gives more than 10,000,001 values"}));
  // A millionth of a step absorbs the rounding of (stop - start) / step.
  const auto count = static_cast<std::size_t>(std::floor(intervals + 1e-6)) + 1;
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i) values[i] = start + static_cast<double>(i) * step;
  if (std::abs(values.back() - stop) <= 1e-6 * std::abs(step)) values.back() = stop;
  // Only a STOP within a millionth of a step of the largest double can overshoot to infinity.
  if (!std::isfinite(values.back()))
    throw ValueRangeError(concat({"'", text, "' reaches beyond the range of a double"}));
  return values;
}

std::vector<double> parse_value_list(std::string_view text) {
  std::vector<double> values;
  for (const std::string_view part : split(text, ',')) values.push_back(finite_number(part, "the value"));
  return values;
}

}  // namespace whipple
