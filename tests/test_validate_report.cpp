// The report model of `whipple validate`: how agreement is counted in digits, when a check
// passes, and what report.json says where the paper prints no value.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "whipple/common/atomic_file.hpp"
#include "whipple/validation/report.hpp"
#include "whipple/validation/report_json.hpp"

namespace {

using namespace whipple::validation;

// Digits are a base-10 logarithm of the error: the expected values below are exact powers
// of ten, compared to 1e-9 digits (the rounding of log10 of a double near 1).
constexpr double kLogTolerance = 1e-9;

TEST(ValidationDigits, RelativeForMagnitudesOfOneOrMore) {
  EXPECT_NEAR(agreement_digits(100.0, 100.0 * (1 + 1e-10)), 10.0, 1e-5);
  EXPECT_NEAR(agreement_digits(-2.0, -2.0 - 2e-6), 6.0, 1e-6);
}

TEST(ValidationDigits, AbsoluteNearZero) {
  EXPECT_NEAR(agreement_digits(0.0, 1e-12), 12.0, kLogTolerance);
  EXPECT_NEAR(agreement_digits(0.004, 0.004 + 1e-8), 8.0, 1e-6);
}

TEST(ValidationDigits, ExactIsCappedAndNanIsZero) {
  EXPECT_EQ(agreement_digits(80.81722, 80.81722), kExactDigits);
  EXPECT_EQ(agreement_digits(1.0, std::nan("")), 0.0);
}

TEST(ValidationChecks, PassWhenTheDigitsReachTheThreshold) {
  EXPECT_TRUE(paper_check("x", 1.0, 1.0 + 1e-14, 13.0).pass);
  EXPECT_FALSE(paper_check("x", 1.0, 1.0 + 1e-12, 13.0).pass);
  const Check residual = bound_check("r", 1e-9, 1e-8);
  EXPECT_TRUE(residual.pass);
  EXPECT_NEAR(residual.digits, 9.0, kLogTolerance);
  EXPECT_NEAR(residual.threshold, 8.0, kLogTolerance);
  EXPECT_FALSE(bound_check("r", 1e-7, 1e-8).pass);
  EXPECT_FALSE(reference_check("x", 1.0, std::nan(""), 1.0).pass);
}

TEST(ValidationReport, FailsWhenOneCheckFails) {
  Report report;
  report.sections.push_back({"a", "", {paper_check("x", 1.0, 1.0, 13.0)}});
  EXPECT_TRUE(report.pass());
  report.sections.push_back({"b", "", {paper_check("y", 1.0, 2.0, 13.0)}});
  EXPECT_FALSE(report.pass());
  EXPECT_EQ(report.sections[1].min_digits(), report.sections[1].checks[0].digits);
}

TEST(ValidationReportJson, PaperIsNullWhereThePaperPrintsNoValue) {
  Report report;
  report.sections.push_back({"s", "", {bound_check("residual", 1e-12, 1e-8), paper_check("x", 2.5, 2.5, 13.0)}});
  const nlohmann::json json = nlohmann::json::parse(report_json(report));
  const auto& checks = json.at("sections").at(0).at("checks");
  EXPECT_TRUE(checks.at(0).at("paper").is_null());
  EXPECT_EQ(checks.at(1).at("paper").get<double>(), 2.5);
  EXPECT_EQ(checks.at(1).at("whipple").get<double>(), 2.5);  // round trip
}

TEST(ValidationAtomicFile, WritesWholeAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / ("whipple_atomic_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  whipple::write_file_atomically(dir / "a.txt", "first");
  whipple::write_file_atomically(dir / "a.txt", "second");
  std::ifstream in(dir / "a.txt");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "second");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  // The message names the path the caller gave and the system's reason, not the temporary file.
  try {
    whipple::write_file_atomically(dir / "missing" / "b.txt", "x");
    ADD_FAILURE() << "a file in a missing folder was written";
  } catch (const whipple::OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write " + (dir / "missing" / "b.txt").string() + ": No such file or directory");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
