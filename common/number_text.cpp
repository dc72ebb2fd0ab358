#include "whipple/common/number_text.hpp"

#include <array>
#include <cassert>
#include <charconv>
#include <limits>
#include <system_error>

namespace whipple {

namespace {

template <typename... Format>
std::string to_text(double value, Format... format) {
  // Ample: 17 digits, sign, point and exponent, or in fixed form the 309 digits of the largest
  // double with up to 80 decimals.
  std::array<char, 400> buffer;
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format...);
  assert(error == std::errc{});  // the buffer fits every double, so to_chars cannot fail
  return std::string(buffer.data(), end);
}

}  // namespace

std::string format_exact(double value) {
  return to_text(value, std::chars_format::general, std::numeric_limits<double>::max_digits10);
}

std::string format_short(double value) { return to_text(value); }

std::string format_fixed(double value, int decimals) {
  std::string text = to_text(value, std::chars_format::fixed, decimals);
  if (text.find('.') != std::string::npos) {
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
  }
  if (text == "-0") text = "0";
  return text;
}

std::string format_significant(double value, int digits) { return to_text(value, std::chars_format::general, digits); }

namespace {

struct Parsed {
  double value{};
  std::errc error{};
  bool whole = false;  ///< the number spans all of the token
};

Parsed parse(std::string_view token) {
  // from_chars refuses a leading '+'; accept one if a digit or point follows it.
  if (token.size() > 1 && token.front() == '+' && token[1] != '+' && token[1] != '-') token.remove_prefix(1);
  Parsed parsed;
  const char* const end = token.data() + token.size();
  const auto [stop, error] = std::from_chars(token.data(), end, parsed.value);
  parsed.error = error;
  parsed.whole = !token.empty() && stop == end;
  return parsed;
}

}  // namespace

std::optional<double> parse_number(std::string_view token) {
  const Parsed parsed = parse(token);
  if (!parsed.whole || parsed.error != std::errc{}) return std::nullopt;
  return parsed.value;
}

bool outside_double_range(std::string_view token) {
  const Parsed parsed = parse(token);
  return parsed.whole && parsed.error == std::errc::result_out_of_range;
}

}  // namespace whipple
