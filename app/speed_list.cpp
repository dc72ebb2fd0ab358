#include "app/speed_list.hpp"

#include "app/usage_error.hpp"
#include "whipple/common/number_text.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace whipple::app {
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

}  // namespace

double parse_number(std::string_view text, std::string_view what) {
  const std::optional<double> value = whipple::parse_number(text);
  if (!value || !std::isfinite(*value)) {
    throw UsageError(std::string(what) + ": '" + std::string(text) + "' is not a finite number");
  }
  return *value;
}

std::vector<double> parse_speed_range(std::string_view text) {
  const auto parts = split(text, ':');
  if (parts.size() != 3) {
    throw UsageError("--speeds: '" + std::string(text) + "' is not of the form START:STOP:STEP");
  }
  const double start = parse_number(parts[0], "--speeds START");
  const double stop = parse_number(parts[1], "--speeds STOP");
  const double step = parse_number(parts[2], "--speeds STEP");
  if (step == 0.0 || (stop - start) * step < 0.0) {
    throw UsageError("--speeds: the step " + std::string(parts[2]) + " does not lead from " + std::string(parts[0]) +
                     " to " + std::string(parts[1]));
  }
  constexpr double kMaxSpeeds = 10'000'001;
  const double intervals = (stop - start) / step;
  if (intervals + 1 > kMaxSpeeds) throw UsageError("--speeds: more than 10,000,001 speeds");
  // A millionth of a step absorbs the rounding of (stop - start) / step.
  const auto count = static_cast<std::size_t>(std::floor(intervals + 1e-6)) + 1;
  std::vector<double> speeds(count);
  for (std::size_t i = 0; i < count; ++i) speeds[i] = start + static_cast<double>(i) * step;
  if (std::abs(speeds.back() - stop) <= 1e-6 * std::abs(step)) speeds.back() = stop;
  return speeds;
}

std::vector<double> parse_speed_list(std::string_view text) {
  std::vector<double> speeds;
  for (const auto part : split(text, ',')) speeds.push_back(parse_number(part, "--speeds"));
  return speeds;
}

}  // namespace whipple::app
