// Damaged parameter files (tests/data/damaged/, one file per finding of the fuzz targets in
// fuzz/ or of damaged copies of data/bicycles): each is refused with a ParameterError that
// names the file, the field where there is one, and the rule, in one line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameters_text.hpp"

namespace whipple {
namespace {

namespace fs = std::filesystem;

/// The error that loading tests/data/damaged/<name> raises.
ParameterError refusal(const std::string& name) {
  const fs::path path = fs::path(WHIPPLE_TEST_DATA_DIR) / "damaged" / name;
  try {
    load_bicycle(path.string());
  } catch (const ParameterError& error) {
    return error;
  }
  ADD_FAILURE() << name << " was loaded";
  return ParameterError(name, "", ParameterRule::unknown_bicycle);
}

void expect_one_line(const ParameterError& error) {
  const std::string message = error.what();
  EXPECT_EQ(message.find_first_of("\n\r"), std::string::npos) << message;
}

TEST(DamagedParameterFiles, AJsonNumberBeyondTheRangeOfADoubleIsRefusedNamingItsField) {
  // Was: exit status 1, "internal error: [json.exception.out_of_range.406] number overflow".
  const ParameterError error = refusal("number_overflow.json");
  EXPECT_EQ(error.rule(), ParameterRule::out_of_range);
  EXPECT_EQ(error.field(), "c.value");
  expect_one_line(error);
}

TEST(DamagedParameterFiles, ANumberThatUnderflowsToASubnormalIsRefused) {
  const ParameterError error = refusal("number_underflow.json");
  EXPECT_EQ(error.rule(), ParameterRule::out_of_range);
  EXPECT_EQ(error.field(), "c");
}

TEST(DamagedParameterFiles, ALineBreakInsideAQuotedValueIsEscapedSoTheMessageIsOneLine) {
  // Was: a two-line message, the carriage return inside the value printed as it is.
  const ParameterError text = refusal("line_break_in_value.txt");
  EXPECT_EQ(text.rule(), ParameterRule::malformed_number);
  EXPECT_NE(std::string(text.what()).find("0.0\\r8"), std::string::npos) << text.what();
  expect_one_line(text);
  const ParameterError json = refusal("line_break_in_key.json");
  EXPECT_EQ(json.rule(), ParameterRule::unknown_field);
  expect_one_line(json);
}

TEST(DamagedParameterFiles, TextThatIsNotUtf8OrEmptyIsRefusedWithItsReason) {
  const ParameterError latin1 = refusal("not_utf8.txt");
  EXPECT_EQ(latin1.rule(), ParameterRule::not_text);
  EXPECT_NE(std::string(latin1.what()).find("is not UTF-8"), std::string::npos) << latin1.what();
  EXPECT_EQ(refusal("empty.txt").rule(), ParameterRule::not_text);
  // A directory is no file.
  EXPECT_THROW(
      {
        try {
          read_parameters_text_file(fs::path(WHIPPLE_TEST_DATA_DIR) / "damaged");
        } catch (const ParameterError& error) {
          EXPECT_EQ(error.rule(), ParameterRule::unreadable_file);
          throw;
        }
      },
      ParameterError);
}

}  // namespace
}  // namespace whipple
