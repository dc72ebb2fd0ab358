#include "whipple/common/number_text.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <system_error>

namespace whipple {

namespace {

#if defined(__cpp_lib_to_chars)

template <typename... Format>
std::string to_text(double value, Format... format) {
  // Ample: 17 digits, sign, point and exponent, or in fixed form the 309 digits of the largest
  // double with up to 80 decimals.
  std::array<char, 400> buffer;
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value, format...);
  assert(error == std::errc{});  // the buffer fits every double, so to_chars cannot fail
  return std::string(buffer.data(), end);
}

std::from_chars_result parse_double(const char* first, const char* last, double& value) {
  return std::from_chars(first, last, value);
}

#else

// A C++ library without the floating-point <charconv> (the libc++ of Debian's emscripten
// 3.1.6, the WebAssembly build): the same text from printf and strtod. to_chars with a
// precision is printf's %.*e, %.*f or %.*g ([charconv.to.chars]); the shortest form is the
// fewest significant digits that strtod reads back as the value, written fixed or scientific,
// whichever is shorter, fixed in a tie.
std::string printf_text(const char* format, int precision, double value) {
  std::array<char, 400> buffer;  // as above: every double fits
  const int length = std::snprintf(buffer.data(), buffer.size(), format, precision, value);
  assert(length > 0 && static_cast<std::size_t>(length) < buffer.size());
  return std::string(buffer.data(), static_cast<std::size_t>(length));
}

std::string shortest_text(double value) {
  if (!std::isfinite(value) || value == 0.0) return printf_text("%.*g", 1, value);
  std::string scientific;
  for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
    scientific = printf_text("%.*e", digits - 1, value);
    if (std::strtod(scientific.c_str(), nullptr) == value) break;
  }
  // scientific: [-]d[.ddd]e(+|-)xx
  const std::size_t e = scientific.find('e');
  const bool negative = scientific.front() == '-';
  std::string digits = scientific.substr(negative ? 1 : 0, e - (negative ? 1 : 0));
  digits.erase(std::remove(digits.begin(), digits.end(), '.'), digits.end());
  const int exponent = std::atoi(scientific.c_str() + e + 1);
  std::string fixed;
  if (exponent < 0) {
    fixed = "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  } else if (static_cast<std::size_t>(exponent) + 1 >= digits.size()) {
    // An integer: of its texts with the fewest characters, the exact one (to_chars takes the one
    // nearest the value), "123456789012345683968" rather than the digits padded with zeros.
    fixed = printf_text("%.*f", 0, std::abs(value));
  } else {
    fixed = digits.substr(0, static_cast<std::size_t>(exponent) + 1) + "." +
            digits.substr(static_cast<std::size_t>(exponent) + 1);
  }
  if (negative) fixed.insert(0, 1, '-');
  return fixed.size() <= scientific.size() ? fixed : scientific;
}

std::string to_text(double value) { return shortest_text(value); }

std::string to_text(double value, std::chars_format format, int precision) {
  return printf_text(format == std::chars_format::fixed ? "%.*f" : "%.*g", precision, value);
}

/// from_chars of a double: no leading space, no hexadecimal form (strtod takes both).
std::from_chars_result parse_double(const char* first, const char* last, double& value) {
  const std::string token(first, last);
  if (token.empty() || std::isspace(static_cast<unsigned char>(token.front())) ||
      token.find_first_of("xX") != std::string::npos)
    return {first, std::errc::invalid_argument};
  char* stop = nullptr;
  errno = 0;
  const double parsed = std::strtod(token.c_str(), &stop);
  if (stop == token.c_str()) return {first, std::errc::invalid_argument};
  const char* const end = first + (stop - token.c_str());
  // Out of range only if no double holds it (zero or infinity): strtod also sets ERANGE for a
  // result that is subnormal (musl, emscripten's C library, does), which from_chars reads as
  // any other double.
  if (errno == ERANGE && (parsed == 0.0 || std::isinf(parsed))) return {end, std::errc::result_out_of_range};
  value = parsed;
  return {end, std::errc{}};
}

#endif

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
  const auto [stop, error] = parse_double(token.data(), end, parsed.value);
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
