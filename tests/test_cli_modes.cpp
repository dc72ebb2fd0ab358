// `whipple modes`: its eigenvalues those of `whipple eigen` to the last bit, its shapes of
// lean 1, its CSV the numbers of its JSON, the phasor figure, and the refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace whipple::test {
namespace {

class ModesCommand : public CommandTest {};

TEST_F(ModesCommand, EigenvaluesAreEigensAndLeanIsOne) {
  const nlohmann::json modes = parse(whipple("modes --speeds 0:10:0.5 --json"));
  const nlohmann::json eigen = parse(whipple("eigen --speeds 0:10:0.5 --json"));
  ASSERT_EQ(modes["speeds"], eigen["speeds"]);
  ASSERT_EQ(modes["modes"].size(), 21u);
  for (std::size_t i = 0; i < 21; ++i) {
    ASSERT_EQ(modes["modes"][i].size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const nlohmann::json& m = modes["modes"][i][k];
      const nlohmann::json& e = eigen["eigenvalues"][i][k];
      // The same sweep, printed with 17 digits: the same doubles.
      EXPECT_EQ(m["eigenvalue"]["re"], e["re"]);
      EXPECT_EQ(m["eigenvalue"]["im"], e["im"]);
      EXPECT_EQ(m["mode"], e["mode"]);
      EXPECT_EQ(m["phi"]["re"], 1.0);
      EXPECT_EQ(m["phi"]["im"], 0.0);
      EXPECT_TRUE(m["delta"].contains("re") && m["delta"].contains("im"));
      EXPECT_GE(m["steer_magnitude"].get<double>(), 0.0);
    }
  }
}

TEST_F(ModesCommand, CsvHoldsTheJsonNumbers) {
  const nlohmann::json doc = parse(whipple("modes --speeds 1:5:2 --json"));
  const CommandRun csv = whipple("modes --speeds 1:5:2 --csv");
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.substr(0, 60), "v [m/s],re1 [1/s],im1 [1/s],mode1,delta re1 [rad/rad],delta ");
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 1u + 4u * 7u);
    EXPECT_EQ(std::stod(cells[0]), doc["speeds"][i].get<double>());
    for (std::size_t k = 0; k < 4; ++k) {
      const nlohmann::json& m = doc["modes"][i][k];
      const std::size_t c = 1 + 7 * k;
      // Both print 17 significant digits: the same doubles.
      EXPECT_EQ(std::stod(cells[c]), m["eigenvalue"]["re"].get<double>());
      EXPECT_EQ(std::stod(cells[c + 1]), m["eigenvalue"]["im"].get<double>());
      EXPECT_EQ(cells[c + 2], m["mode"].get<std::string>());
      EXPECT_EQ(std::stod(cells[c + 3]), m["delta"]["re"].get<double>());
      EXPECT_EQ(std::stod(cells[c + 4]), m["delta"]["im"].get<double>());
      EXPECT_EQ(std::stod(cells[c + 5]), m["steer_magnitude"].get<double>());
      EXPECT_EQ(std::stod(cells[c + 6]), m["steer_phase_deg"].get<double>());
    }
  }
}

TEST_F(ModesCommand, PhasorFigure) {
  const fs::path folder = dir_ / "modes";
  const CommandRun run = whipple("modes --speed 5 --figure " + folder.string());
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* file : {"mode_shapes.png", "mode_shapes.svg", "mode_shapes.csv"})
    EXPECT_TRUE(fs::is_regular_file(folder / file)) << file;
  EXPECT_NE(run.out.find("figure: "), std::string::npos) << run.out;
}

TEST_F(ModesCommand, Refusals) {
  expect_bad_input("modes");                                                     // no speed
  expect_bad_input("modes --speed nan");                                         // not finite
  expect_bad_input("modes --speed 1 --speeds 0:1:0.5");                          // both
  expect_bad_input("modes --speeds 0:1:0.5 --figure " + (dir_ / "f").string());  // figure at one speed
  expect_bad_input("modes --speed 1 --json --csv");
  EXPECT_FALSE(fs::exists(dir_ / "f"));
}

}  // namespace
}  // namespace whipple::test
