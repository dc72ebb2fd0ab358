// The `whipple` command as other programs use it: JSON and CSV they can parse, numbers that
// round-trip (17 significant digits), and for bad input exit status 2, one line on stderr
// and nothing on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace {

namespace fs = std::filesystem;
using whipple::test::CommandRun;
using whipple::test::CommandTest;
using whipple::test::parse;

TEST_F(CommandTest, MatricesJsonCarriesEveryDigitOfTheLibrary) {
  const auto json = parse(whipple("matrices --json"));
  const whipple::LinearModel model = whipple::linear_model(whipple::benchmark_bicycle().values);
  EXPECT_EQ(json["bicycle"], "benchmark");
  // 17 significant digits round-trip a double exactly, so equality is the right test.
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(json["M"][i][j].get<double>(), model.M(i, j));
      EXPECT_EQ(json["C1"][i][j].get<double>(), model.C1(i, j));
      EXPECT_EQ(json["K0"][i][j].get<double>(), model.K0(i, j));
      EXPECT_EQ(json["K2"][i][j].get<double>(), model.K2(i, j));
    }
  }
}

TEST_F(CommandTest, EigenJsonListsFourLabelledEigenvaluesPerSpeed) {
  const auto json = parse(whipple("eigen --speeds 0:10:1 --json"));
  ASSERT_EQ(json["speeds"].size(), 11u);
  ASSERT_EQ(json["eigenvalues"].size(), 11u);
  const whipple::ParameterSet bicycle = whipple::benchmark_bicycle();
  const auto model = whipple::linear_model(bicycle.values);
  const std::vector<double> speeds = json["speeds"].get<std::vector<double>>();
  EXPECT_EQ(speeds.back(), 10.0);  // the range ends exactly at STOP
  const auto sweep = whipple::eigen_sweep(model, speeds, bicycle.values.g);
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    ASSERT_EQ(json["eigenvalues"][k].size(), 4u);
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const auto& entry = json["eigenvalues"][k][slot];
      EXPECT_EQ(entry["re"].get<double>(), sweep[k].pairs[slot].value.real());
      EXPECT_EQ(entry["im"].get<double>(), sweep[k].pairs[slot].value.imag());
      EXPECT_EQ(entry["mode"].get<std::string>(), whipple::to_string(sweep[k].pairs[slot].mode));
    }
  }
}

TEST_F(CommandTest, EigenCsvHasAHeaderAndOneRowPerSpeed) {
  const CommandRun run = whipple("eigen --speeds -1:1:0.5 --csv");
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header.rfind("v [m/s],re1 [1/s],im1 [1/s],mode1", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(lines, line);) ++rows;
  EXPECT_EQ(rows, 5);
}

TEST_F(CommandTest, SpeedsAreReadAsParameterFilesReadNumbers) {
  // The same parser as parameter files (whipple::parse_number): a leading '+' is allowed.
  // Exact comparison: the parser rounds correctly and 0 + 1 * 1.5 is exact.
  const auto json = parse(whipple("eigen --speeds +0:+3:+1.5 --json"));
  EXPECT_EQ(json["speeds"].get<std::vector<double>>(), (std::vector<double>{0.0, 1.5, 3.0}));
  expect_bad_input("eigen --speeds 0:nan:1");
  expect_bad_input("eigen --speeds 0:+-2:1");
}

TEST_F(CommandTest, SpeedsJsonGivesTheCriticalSpeedsAndNullWhereAbsent) {
  const auto json = parse(whipple("speeds --json"));
  const whipple::ParameterSet bicycle = whipple::benchmark_bicycle();
  const auto speeds = whipple::critical_speeds(whipple::linear_model(bicycle.values), bicycle.values.g);
  EXPECT_EQ(json["v_d"].get<double>(), *speeds.v_d);
  EXPECT_EQ(json["v_w"].get<double>(), *speeds.v_w);
  EXPECT_EQ(json["v_c"].get<double>(), *speeds.v_c);

  const fs::path skate = whipple::data_directory() / "bicycles" / "TmsBenchmark.txt";
  const auto skate_json = parse(whipple("speeds --json --bicycle " + skate.string()));
  const whipple::ParameterSet tms = whipple::load_bicycle(skate.string());
  const auto tms_speeds = whipple::critical_speeds(whipple::linear_model(tms.values), tms.values.g);
  for (const auto& [key, value] :
       {std::pair{"v_d", tms_speeds.v_d}, {"v_w", tms_speeds.v_w}, {"v_c", tms_speeds.v_c}}) {
    if (value) {
      EXPECT_EQ(skate_json[key].get<double>(), *value) << key;
    } else {
      EXPECT_TRUE(skate_json[key].is_null()) << key;
    }
  }
}

TEST_F(CommandTest, ParamsJsonReadsBackAsTheSameBicycle) {
  const CommandRun run = whipple("params --json --bicycle simplified");
  ASSERT_EQ(run.status, 0) << run.err;
  const fs::path file = write("simplified.json", run.out);
  const whipple::ParameterSet back = whipple::load_bicycle(file.string());
  EXPECT_EQ(back.values, whipple::simplified_benchmark_bicycle().values);
}

TEST_F(CommandTest, EverySubcommandHasHelp) {
  for (const std::string command : {"params", "matrices", "eigen", "speeds"}) {
    const CommandRun run = whipple(command + " --help");
    EXPECT_EQ(run.status, 0) << command;
    EXPECT_NE(run.out.find("--bicycle"), std::string::npos) << command << ": " << run.out;
  }
}

TEST_F(CommandTest, BadInputExitsWithStatus2AndOneLine) {
  expect_bad_input("matrices --no-such-option");
  expect_bad_input("no-such-command");
  expect_bad_input("eigen --speed fast");
  expect_bad_input("eigen --speed inf");
  expect_bad_input("eigen");
  expect_bad_input("eigen --speed 1 --speeds 0:1:0.5");
  expect_bad_input("eigen --speeds 0:10:0");
  expect_bad_input("eigen --speeds 0:10:-1");
  expect_bad_input("eigen --speeds 0:10");
  expect_bad_input("matrices --bicycle no-such-bicycle");
  expect_bad_input("matrices --bicycle " + (dir_ / "missing.txt").string());
  expect_bad_input("eigen --json --csv --speed 1");
}

TEST_F(CommandTest, AnInvalidParameterFileNamesItsFieldAndExitsWith2) {
  std::ostringstream text;
  whipple::write_parameters_json(text, whipple::benchmark_bicycle());
  auto json = nlohmann::json::parse(text.str());
  json["parameters"]["mB"] = -85.0;
  const fs::path file = write("negative.json", json.dump());
  expect_bad_input("matrices --bicycle " + file.string());
  const CommandRun run = whipple("matrices --bicycle " + file.string());
  EXPECT_NE(run.err.find("mB"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("negative.json"), std::string::npos) << run.err;
}

}  // namespace
