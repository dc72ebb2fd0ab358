// whipple/common/number_text.hpp against the texts C++ specifies ([charconv.to.chars]: the
// shortest form that reads back exactly, fixed or scientific whichever is shorter, fixed in a
// tie; with a precision, printf's %.*e, %.*f, %.*g). Natively these run std::to_chars and
// std::from_chars; in the WebAssembly build (tests/wasm), whose C++ library lacks the
// floating-point <charconv>, the same tests run number_text.cpp's snprintf and strtod fallback,
// so both branches answer the same texts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "whipple/common/number_text.hpp"

namespace whipple {
namespace {

// The bits of a double and back (memcpy: the libc++ of emscripten 3.1.6 has no std::bit_cast).
std::uint64_t bits_of(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
double double_of(std::uint64_t bits) {
  double value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

TEST(NumberText, ShortestFormChoosesTheShorterOfFixedAndScientific) {
  EXPECT_EQ(format_short(0.1), "0.1");
  EXPECT_EQ(format_short(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_short(-2.5), "-2.5");
  EXPECT_EQ(format_short(100.0), "100");
  EXPECT_EQ(format_short(123456.0), "123456");
  EXPECT_EQ(format_short(9007199254740992.0), "9007199254740992");  // 2^53: 16 digits, fixed shorter
  EXPECT_EQ(format_short(1e16), "1e+16");
  EXPECT_EQ(format_short(1e22), "1e+22");
  // 21 digits fixed against 22 scientific: fixed, and of the fixed texts of 21 digits that read
  // back as the value, the one nearest it, the exact integer (not the 17 digits padded with zeros).
  EXPECT_EQ(format_short(123456789012345680000.0), "123456789012345683968");
  EXPECT_EQ(format_short(1e17 + 16), "100000000000000016");
  EXPECT_EQ(format_short(0.001), "0.001");  // a tie (5 characters each): fixed
  EXPECT_EQ(format_short(0.0001), "1e-04");
  EXPECT_EQ(format_short(1e-7), "1e-07");
  EXPECT_EQ(format_short(0.000123), "0.000123");
  EXPECT_EQ(format_short(std::numeric_limits<double>::denorm_min()), "5e-324");
  EXPECT_EQ(format_short(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(format_short(0.0), "0");
  EXPECT_EQ(format_short(-0.0), "-0");
  EXPECT_EQ(format_short(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_short(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_short(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(NumberText, ShortestFormReadsBackExactly) {
  // Doubles of every magnitude from random bit patterns (a fixed seed): each shortest text
  // parses back to the same double, bit for bit, and is no longer than the 17-digit text.
  std::mt19937_64 random_bits(20070301);
  int checked = 0;
  while (checked < 2000) {
    const double value = double_of(random_bits());
    if (!std::isfinite(value)) continue;
    ++checked;
    const std::string text = format_short(value);
    const std::optional<double> back = parse_number(text);
    ASSERT_TRUE(back.has_value()) << text;
    EXPECT_EQ(bits_of(*back), bits_of(value)) << text;
    EXPECT_LE(text.size(), format_exact(value).size()) << text;
  }
}

TEST(NumberText, ExactFormHasSeventeenSignificantDigits) {
  EXPECT_EQ(format_exact(0.1), "0.10000000000000001");
  EXPECT_EQ(format_exact(1.0), "1");
  EXPECT_EQ(format_exact(-1.5), "-1.5");
  EXPECT_EQ(format_exact(1e22), "1e+22");
  EXPECT_EQ(format_exact(1.0 / 3.0), "0.33333333333333331");
  EXPECT_EQ(format_exact(2.0 / 3.0 * 1e-5), "6.6666666666666666e-06");
}

TEST(NumberText, FixedFormRoundsAndDropsTrailingZeros) {
  EXPECT_EQ(format_fixed(2.5, 3), "2.5");
  EXPECT_EQ(format_fixed(123.456, 1), "123.5");
  EXPECT_EQ(format_fixed(1.005, 2), "1");  // 1.005 is 1.00499999999999989... as a double
  EXPECT_EQ(format_fixed(-3.0, 4), "-3");
  EXPECT_EQ(format_fixed(0.25, 2), "0.25");
  EXPECT_EQ(format_fixed(-0.0001, 2), "0");  // rounds to zero: no "-0"
  EXPECT_EQ(format_fixed(-0.0, 0), "0");
  EXPECT_EQ(format_fixed(1e20, 0), "100000000000000000000");
  EXPECT_EQ(format_fixed(0.1, 20), "0.10000000000000000555");
}

TEST(NumberText, SignificantFormIsPrintfsGeneral) {
  EXPECT_EQ(format_significant(3.14159, 3), "3.14");
  EXPECT_EQ(format_significant(4.6, 6), "4.6");
  EXPECT_EQ(format_significant(1234567.0, 3), "1.23e+06");
  EXPECT_EQ(format_significant(0.0001234, 2), "0.00012");
  EXPECT_EQ(format_significant(1.5e-10, 4), "1.5e-10");
  EXPECT_EQ(format_significant(-0.5, 1), "-0.5");
}

TEST(NumberText, ParsesWholeTokensOnly) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number("+2"), 2.0);
  EXPECT_EQ(parse_number("-0.25e1"), -2.5);
  EXPECT_EQ(parse_number(".5"), 0.5);
  EXPECT_EQ(parse_number("0.1"), 0.1);        // correctly rounded, as the compiler rounds the literal
  EXPECT_EQ(parse_number("1e-310"), 1e-310);  // a subnormal: a double holds it
  for (const char* refused : {"", " 1", "1 ", "1.5x", "abc", "++1", "+-1", "0x10", "1e", "--1"}) {
    EXPECT_EQ(parse_number(refused), std::nullopt) << '"' << refused << '"';
    EXPECT_FALSE(outside_double_range(refused)) << '"' << refused << '"';
  }
}

TEST(NumberText, TellsNumbersOutsideTheDoubleRange) {
  for (const char* outside : {"1e309", "-1e400", "1e-400", "+2e-330"}) {
    EXPECT_EQ(parse_number(outside), std::nullopt) << outside;
    EXPECT_TRUE(outside_double_range(outside)) << outside;
  }
  EXPECT_FALSE(outside_double_range("1e308"));
  EXPECT_FALSE(outside_double_range("4.9e-324"));  // rounds to the smallest subnormal
  EXPECT_EQ(parse_number("4.9e-324"), std::numeric_limits<double>::denorm_min());
}

}  // namespace
}  // namespace whipple
