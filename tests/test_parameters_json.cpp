// The JSON reader and writer (whipple/core/parameters_json.hpp): every reader error, the symmetry
// keys, and exact round trips.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "test_parameters_expect.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameters_json.hpp"

namespace whipple {
namespace {

using test::expect_parameter_error;

constexpr const char* kJsonSource = "bicycle.json";

std::string json_written(const ParameterSet& set) {
  std::ostringstream out;
  write_parameters_json(out, set);
  return out.str();
}

ParameterSet json_read(const std::string& text) {
  std::istringstream in(text);
  return read_parameters_json(in, kJsonSource, "unnamed");
}

// The benchmark as JSON with the entry of `field` replaced by `entry` (a JSON fragment
// `"key": value`, or "" to drop it). The writer puts one entry per line.
std::string benchmark_with(const std::string& field, const std::string& entry) {
  std::string text = json_written(benchmark_bicycle());
  const std::size_t start = text.find("\"" + field + "\": ");
  const std::size_t end = text.find('\n', start);
  const bool last = text[end - 1] != ',';
  if (!entry.empty()) return text.replace(start, end - start, entry + (last ? "" : ","));
  const std::size_t line_start = text.rfind('\n', start) + 1;
  text.erase(line_start, end + 1 - line_start);
  if (last) text.erase(text.rfind(',', line_start), 1);
  return text;
}

void expect_json_error(const std::string& text, ParameterRule rule, std::string_view field) {
  expect_parameter_error([&] { json_read(text); }, rule, kJsonSource, field);
}

// Exact: 17 significant digits identify a double and the parser rounds correctly.
void expect_json_round_trip(const ParameterSet& set) {
  EXPECT_EQ(json_read(json_written(set)), set) << json_written(set);
}

TEST(parametersJson, RoundTripsBuiltInsExactly) {
  expect_json_round_trip(benchmark_bicycle());
  expect_json_round_trip(simplified_benchmark_bicycle());
}

TEST(parametersJson, RoundTripsRandomSetsExactly) {
  std::mt19937_64 random(2007);
  for (int trial = 0; trial < 200; ++trial)
    expect_json_round_trip(test::random_parameter_set(random, "random \"quoted\" name"));
}

TEST(parametersJson, RoundTripsNegativeZero) {
  // -0 compares equal to 0, so the sign is checked: JSON's "-0" is the integer 0 to the
  // parser, and the writer must keep the sign (a fuzzed input found it).
  const ParameterSet set = json_read(benchmark_with("zB", "\"zB\": {\"value\": -0.0, \"uncertainty\": 0.01}"));
  ASSERT_TRUE(std::signbit(set.values.zB));
  const ParameterSet again = json_read(json_written(set));
  EXPECT_TRUE(std::signbit(again.values.zB)) << json_written(set);
}

TEST(parametersJson, AcceptsPlainNumbersAndValueObjects) {
  const std::string text = benchmark_with("w", "\"w\": 1.02");
  const ParameterSet set = json_read(text);
  EXPECT_EQ(set.values, benchmark_bicycle().values);
  EXPECT_EQ(set.uncertainty(&BicycleParameters::w), std::nullopt);
  EXPECT_EQ(set.uncertainty(&BicycleParameters::c), 0.0);
  EXPECT_EQ(set.name, "benchmark");
}

TEST(parametersJson, NameDefaultsWhenAbsent) {
  std::string text = json_written(benchmark_bicycle());
  text.erase(text.find("\"name\""), text.find('\n', text.find("\"name\"")) - text.find("\"name\"") + 1);
  EXPECT_EQ(json_read(text).name, "unnamed");
}

TEST(parametersJson, RefusesMalformedJson) {
  expect_json_error("{\"name\": \"x\", \"parameters\": {", ParameterRule::malformed_json, "");
}

TEST(parametersJson, RefusesWrongTypes) {
  expect_json_error(benchmark_with("w", "\"w\": \"1.02\""), ParameterRule::wrong_type, "w");
  expect_json_error(benchmark_with("w", "\"w\": null"), ParameterRule::wrong_type, "w");
  expect_json_error(benchmark_with("c", "\"c\": {\"value\": 0.08, \"uncertainty\": [0]}"), ParameterRule::wrong_type,
                    "c");
  expect_json_error("[1, 2]", ParameterRule::wrong_type, "");
  expect_json_error("{\"name\": 3, \"parameters\": {}}", ParameterRule::wrong_type, "name");
  expect_json_error("{\"parameters\": [1]}", ParameterRule::wrong_type, "parameters");
}

TEST(parametersJson, RefusesMissingName) {
  expect_json_error(benchmark_with("mH", ""), ParameterRule::missing_field, "mH");
  expect_json_error(benchmark_with("c", "\"c\": {\"uncertainty\": 0.01}"), ParameterRule::missing_field, "c.value");
  expect_json_error("{\"name\": \"x\"}", ParameterRule::missing_field, "parameters");
}

TEST(parametersJson, RefusesRepeatedName) {
  // nlohmann::json alone would keep the last "w"; the reader notices the repetition.
  expect_json_error(benchmark_with("w", "\"w\": 1.02, \"w\": 1.5"), ParameterRule::repeated_field, "w");
}

TEST(parametersJson, RefusesUnknownNameSuggestingNearest) {
  const auto expect_suggestion = [](const std::string& text, std::string_view field, const std::string& suggestion) {
    expect_json_error(text, ParameterRule::unknown_field, field);
    try {
      json_read(text);
    } catch (const ParameterError& error) {
      EXPECT_NE(std::string(error.what()).find("did you mean '" + suggestion + "'?"), std::string::npos)
          << error.what();
    }
  };
  expect_suggestion(benchmark_with("IRxx", "\"IRx\": 0.0603"), "IRx", "IRxx");
  expect_suggestion(benchmark_with("c", "\"c\": {\"valeu\": 0.08}"), "c.valeu", "value");
  std::string text = json_written(benchmark_bicycle());
  text.replace(text.find("\"parameters\""), 12, "\"parameter\"");
  expect_suggestion(text, "parameter", "parameters");
}

TEST(parametersJson, SymmetryKeysMustAgree) {
  const BicycleParameters benchmark = benchmark_bicycle().values;
  const std::string agreeing =
      benchmark_with("w", "\"w\": 1.02, \"IRzz\": " + format_exact(benchmark.IRxx) + ", \"yH\": 0");
  EXPECT_EQ(json_read(agreeing).values, benchmark);
  expect_json_error(benchmark_with("w", "\"w\": 1.02, \"IFzz\": {\"value\": 0.2}"), ParameterRule::symmetry_mismatch,
                    "IFzz");
  expect_json_error(benchmark_with("w", "\"w\": 1.02, \"yB\": 0.02"), ParameterRule::symmetry_mismatch, "yB");
}

TEST(parametersJson, ValidatesWhatItReads) {
  expect_json_error(benchmark_with("lam", "\"lam\": 1.6"), ParameterRule::steer_tilt_range, "lam");
}

}  // namespace
}  // namespace whipple
