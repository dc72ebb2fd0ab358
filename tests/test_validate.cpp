// `whipple validate` as a researcher runs it: every check passes (exit status 0), report.json
// holds every section the paper calls for, and each figure is a real, non-empty PNG and SVG.
// The command runs once for the whole suite (about 5 s, most of it matplotlib).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "whipple/common/installation.hpp"

namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ValidateCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("whipple_validate_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::string command = WHIPPLE_EXECUTABLE;
    command += " validate --output ";
    command += (dir_ / "out").string();
    command += " >";
    command += (dir_ / "stdout").string();
    command += " 2>";
    command += (dir_ / "stderr").string();
    const int raw = std::system(command.c_str());
    status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static nlohmann::json report() { return nlohmann::json::parse(read_file(dir_ / "out" / "report.json")); }

  static inline fs::path dir_;
  static inline int status_ = -1;
};

TEST_F(ValidateCommand, EveryCheckPassesAndTheExitStatusSaysSo) {
  const nlohmann::json json = report();
  for (const auto& section : json.at("sections")) {
    for (const auto& check : section.at("checks")) {
      EXPECT_TRUE(check.at("pass").get<bool>()) << section.at("name") << ": " << check.at("quantity") << " agrees to "
                                                << check.at("digits") << " digits, needs " << check.at("threshold");
    }
  }
  EXPECT_TRUE(json.at("pass").get<bool>());
  EXPECT_EQ(status_, 0) << read_file(dir_ / "stderr");
}

TEST_F(ValidateCommand, ReportJsonHoldsEverySection) {
  // The sections the report must have, by the start of their names.
  const std::array<std::string, 15> required{
      "(6.1)-(6.4)",
      "Supplementary section 5",
      "Table 2 (a)",
      "Table 2 (b)",
      "Table 2 (c)",
      "Table 3",
      "Table 4",
      "Symmetry of (6.5)",
      "Numerical linearization by finite differences, benchmark",
      "Numerical linearization by finite differences, simplified benchmark",
      "Numerical linearization by automatic differentiation, benchmark",
      "Numerical linearization by automatic differentiation, simplified benchmark",
      "Section 8",
      "Upright normal forces",
      "Mirror symmetry"};
  const nlohmann::json json = report();
  for (const std::string& name : required) {
    bool found = false;
    for (const auto& section : json.at("sections")) {
      const std::string actual = section.at("name");
      if (actual.starts_with(name)) {
        found = true;
        EXPECT_FALSE(section.at("checks").empty()) << actual;
      }
    }
    EXPECT_TRUE(found) << "no section " << name;
  }
  for (const char* key : {"whipple_version", "commit", "sections", "figures"}) EXPECT_TRUE(json.contains(key)) << key;
  for (const auto& section : json.at("sections")) {
    for (const auto& check : section.at("checks")) {
      for (const char* key : {"quantity", "paper", "whipple", "digits", "threshold", "pass"}) {
        EXPECT_TRUE(check.contains(key)) << section.at("name") << ": " << key;
      }
    }
  }
}

TEST_F(ValidateCommand, EveryFigureIsANonEmptyPngAndSvg) {
  const nlohmann::json json = report();
  // Figure 3 for both bicycles, Figure 4, the lean and the energy error: each PNG and SVG.
  ASSERT_EQ(json.at("figures").size(), 10u);
  static const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
  for (const auto& figure : json.at("figures")) {
    const std::string name = figure;
    const std::string bytes = read_file(dir_ / "out" / name);
    ASSERT_GT(bytes.size(), 1000u) << name;
    if (name.ends_with(".png")) {
      EXPECT_EQ(bytes.substr(0, 8), kPngSignature) << name;
    } else {
      ASSERT_TRUE(name.ends_with(".svg")) << name;
      EXPECT_TRUE(bytes.starts_with("<?xml")) << name;
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << name;
      EXPECT_NE(bytes.find("</svg>"), std::string::npos) << name;
    }
  }
}

TEST_F(ValidateCommand, WritesTheReportsWholeAndReportsProgress) {
  const std::string markdown = read_file(dir_ / "out" / "report.md");
  EXPECT_NE(markdown.find("## Summary"), std::string::npos);
  EXPECT_NE(markdown.find("git commit: "), std::string::npos);
  for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  EXPECT_NE(read_file(dir_ / "stderr").find("whipple validate ["), std::string::npos);
  EXPECT_NE(read_file(dir_ / "stdout").find("checks in"), std::string::npos);
}

TEST_F(ValidateCommand, WritesTheSection8PageBesideFigure4AndLinksIt) {
  const std::string page = read_file(dir_ / "out" / "figure4.html");
  EXPECT_NE(page.find("id=\"whipple-run\""), std::string::npos) << "the run's data in the page";
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos) << "three.js r111 inlined";
  EXPECT_EQ(report().at("animation_page"), "figure4.html");
  EXPECT_NE(read_file(dir_ / "out" / "report.md").find("](figure4.html)"), std::string::npos);
}

}  // namespace

namespace {

/// Runs `whipple validate` with `arguments`; the exit status.
int run_validate(const std::string& arguments, const fs::path& dir) {
  std::string command = WHIPPLE_EXECUTABLE;
  command += " validate ";
  command += arguments;
  command += " >";
  command += (dir / "stdout").string();
  command += " 2>";
  command += (dir / "stderr").string();
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

/// A copy of data/reference in which one printed value is changed in its last digit.
class TamperedReference : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("whipple_validate_tampered_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "reference");
    for (const auto& entry : fs::directory_iterator(whipple::data_directory() / "reference")) {
      fs::copy_file(entry.path(), dir_ / "reference" / entry.path().filename());
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
};

TEST_F(TamperedReference, OneWrongPrintedValueFailsItsCheckAndTheExitStatus) {
  const fs::path file = dir_ / "reference" / "benchmark_matrices.json";
  nlohmann::json json = nlohmann::json::parse(read_file(file));
  json["M"][0][0] = json["M"][0][0].get<double>() + 1e-5;  // 80.81722 -> 80.81723
  std::ofstream(file) << json.dump();
  const int status =
      run_validate("--reference " + (dir_ / "reference").string() + " --output " + (dir_ / "out").string(), dir_);
  EXPECT_EQ(status, 1) << read_file(dir_ / "stderr");
  const nlohmann::json report = nlohmann::json::parse(read_file(dir_ / "out" / "report.json"));
  EXPECT_FALSE(report.at("pass").get<bool>());
  int failed = 0;
  for (const auto& section : report.at("sections")) {
    for (const auto& check : section.at("checks")) {
      if (!check.at("pass").get<bool>()) {
        ++failed;
        EXPECT_EQ(check.at("quantity"), "M[phi,phi] [kg m^2]");
      }
    }
  }
  EXPECT_EQ(failed, 1);
  EXPECT_NE(read_file(dir_ / "stdout").find("FAIL"), std::string::npos);
}

TEST_F(TamperedReference, AMissingReferenceFileExitsTwoNamingIt) {
  fs::remove(dir_ / "reference" / "benchmark_table2a.json");
  const int status =
      run_validate("--reference " + (dir_ / "reference").string() + " --output " + (dir_ / "out").string(), dir_);
  EXPECT_EQ(status, 2);
  EXPECT_TRUE(read_file(dir_ / "stdout").empty());
  const std::string err = read_file(dir_ / "stderr");
  EXPECT_NE(err.find("benchmark_table2a.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir_ / "out" / "report.json"));
}

/// The page is optional: without three.js validate still passes, writes no page (none of an
/// earlier run left either) and says why once, on stderr and in report.md.
TEST(ValidateWithoutThreeJs, SucceedsAndSaysThePageWasNotWritten) {
  const fs::path dir = fs::temp_directory_path() / ("whipple_validate_no_three_" + std::to_string(::getpid()));
  fs::create_directories(dir / "no-three");
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out" / "figure4.html") << "an earlier run's page";
  ::setenv("WHIPPLE_THREE_DIR", (dir / "no-three").c_str(), 1);
  const int status = run_validate("--output " + (dir / "out").string(), dir);
  ::unsetenv("WHIPPLE_THREE_DIR");
  const std::string err = read_file(dir / "stderr");
  EXPECT_EQ(status, 0) << err;
  EXPECT_FALSE(fs::exists(dir / "out" / "figure4.html"));
  std::size_t lines = 0;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    if (line.find("figure4.html was not written") == std::string::npos) continue;
    ++lines;
    EXPECT_NE(line.find("three.min.js"), std::string::npos) << line;
  }
  EXPECT_EQ(lines, 1u) << err;
  const std::string markdown = read_file(dir / "out" / "report.md");
  EXPECT_NE(markdown.find("animation page was not written: "), std::string::npos);
  EXPECT_EQ(markdown.find("](figure4.html)"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
