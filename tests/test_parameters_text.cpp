// The text reader and writer (whipple/core/parameters_text.hpp): every reader error, the
// symmetry keys, and exact round trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_parameters_expect.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameters_text.hpp"

namespace whipple {
namespace {

using test::expect_parameter_error;

constexpr const char* kTextSource = "bicycle.txt";

std::string text_written(const ParameterSet& set) {
  std::ostringstream out;
  write_parameters_text(out, set);
  return out.str();
}

ParameterSet text_read(const std::string& text) {
  std::istringstream in(text);
  return read_parameters_text(in, kTextSource, "bicycle");
}

std::size_t line_count(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The benchmark as text, with the line of `field` removed.
std::string benchmark_without(const std::string& field) {
  std::istringstream in(text_written(benchmark_bicycle()));
  std::string text, line;
  while (std::getline(in, line))
    if (line.rfind(field + " = ", 0) != 0) text += line + "\n";
  return text;
}

// The benchmark as text plus `line` at the end; `number` receives that line's number.
std::string benchmark_plus(const std::string& line, std::size_t& number) {
  const std::string text = text_written(benchmark_bicycle());
  number = line_count(text) + 1;
  return text + line + "\n";
}

void expect_text_error(const std::string& text, ParameterRule rule, std::string_view field,
                       std::optional<std::size_t> line) {
  expect_parameter_error([&] { text_read(text); }, rule, kTextSource, field, line);
}

// Equality is exact in every round trip: 17 significant digits identify a double uniquely
// and std::from_chars rounds correctly, so nothing may change.
void expect_text_round_trip(const ParameterSet& set) {
  std::istringstream in(text_written(set));
  EXPECT_EQ(read_parameters_text(in, kTextSource, set.name), set) << text_written(set);
}

TEST(parametersText, RoundTripsBuiltInsExactly) {
  expect_text_round_trip(benchmark_bicycle());
  expect_text_round_trip(simplified_benchmark_bicycle());
}

TEST(parametersText, RoundTripsRandomSetsExactly) {
  std::mt19937_64 random(1955);
  for (int trial = 0; trial < 200; ++trial) expect_text_round_trip(test::random_parameter_set(random, "random"));
}

TEST(parametersText, AcceptsCommentsBlankLinesAnyOrderAndSpacing) {
  const std::string text = text_written(benchmark_bicycle());
  std::istringstream in(text);
  std::string line, reordered = "# a comment\n\n";
  std::vector<std::string> lines;
  while (std::getline(in, line)) lines.push_back(line);
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) reordered += "  " + *it + "  # note\n\n";
  EXPECT_EQ(text_read(reordered).values, benchmark_bicycle().values);
}

TEST(parametersText, RefusesMalformedLine) {
  std::size_t line = 0;
  const std::string text = benchmark_plus("yB 0.0", line);
  expect_text_error(text, ParameterRule::malformed_line, "", line);
}

TEST(parametersText, RefusesMalformedNumber) {
  std::string text = benchmark_without("c");
  text += "c = 1.0x\n";
  expect_text_error(text, ParameterRule::malformed_number, "c", line_count(text));
  text = benchmark_without("c") + "c = 0.08+/-0.0.1\n";
  expect_text_error(text, ParameterRule::malformed_number, "c", line_count(text));
  text = benchmark_without("c") + "c =\n";
  expect_text_error(text, ParameterRule::malformed_number, "c", line_count(text));
}

TEST(parametersText, RefusesMissingName) {
  expect_text_error(benchmark_without("mH"), ParameterRule::missing_field, "mH", std::nullopt);
}

TEST(parametersText, RefusesRepeatedName) {
  std::size_t line = 0;
  const std::string text = benchmark_plus("w = 1.02", line);
  expect_text_error(text, ParameterRule::repeated_field, "w", line);
  const std::string twice = benchmark_plus("IRzz = 0.0603\nIRzz = 0.0603", line);
  expect_text_error(twice, ParameterRule::repeated_field, "IRzz", line + 1);
}

TEST(parametersText, RefusesUnknownNameSuggestingNearest) {
  std::string text = benchmark_without("IRxx") + "IRx = 0.0603\n";
  expect_text_error(text, ParameterRule::unknown_field, "IRx", line_count(text));
  try {
    text_read(text);
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean 'IRxx'?"), std::string::npos) << error.what();
  }
}

TEST(parametersText, AcceptsSymmetryKeysThatAgree) {
  const BicycleParameters benchmark = benchmark_bicycle().values;
  std::size_t line = 0;
  // IRzz exactly IRxx, IFzz within the documented relative 1e-12, y offsets zero.
  const std::string text = benchmark_plus("IRzz = " + format_exact(benchmark.IRxx) + "+/-0.001\nIFzz = " +
                                              format_exact(benchmark.IFxx * (1 + 5e-13)) + "\nyB = 0.0\nyH = -0.0",
                                          line);
  EXPECT_EQ(text_read(text).values, benchmark);
}

TEST(parametersText, RefusesSymmetryKeysThatDisagree) {
  const BicycleParameters benchmark = benchmark_bicycle().values;
  std::size_t line = 0;
  std::string text = benchmark_plus("IFzz = " + format_exact(benchmark.IFxx * (1 + 1e-9)), line);
  expect_text_error(text, ParameterRule::symmetry_mismatch, "IFzz", line);
  text = benchmark_plus("IRzz = 0.1", line);
  expect_text_error(text, ParameterRule::symmetry_mismatch, "IRzz", line);
  text = benchmark_plus("yB = 0.01", line);
  expect_text_error(text, ParameterRule::symmetry_mismatch, "yB", line);
  text = benchmark_plus("yH = -0.001", line);
  expect_text_error(text, ParameterRule::symmetry_mismatch, "yH", line);
}

TEST(parametersText, ValidatesWhatItReads) {
  std::string text = benchmark_without("mB") + "mB = -85\n";
  expect_text_error(text, ParameterRule::negative_mass, "mB", std::nullopt);
}

TEST(parametersText, KeepsUncertaintiesAndTheirAbsence) {
  std::string text = benchmark_without("IBxx") + "IBxx = 9.2+/-0.05\n";
  text = text.substr(0, text.find("g = ")) + "g = 9.81\n" + text.substr(text.find('\n', text.find("g = ")) + 1);
  const ParameterSet set = text_read(text);
  EXPECT_EQ(set.uncertainty(&BicycleParameters::IBxx), parse_number("0.05"));
  EXPECT_EQ(set.uncertainty(&BicycleParameters::g), std::nullopt);
  expect_text_round_trip(set);
}

}  // namespace
}  // namespace whipple
