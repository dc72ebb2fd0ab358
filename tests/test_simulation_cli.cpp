// `whipple simulate` as other programs use it: the JSON summary with the documented keys and
// every digit of the library's run, the CSV with a unit in each header and one row per
// output time, bad input refused with exit status 2, one line, no output, no file, and the
// exit status 0 for "completed" and "fell", 3 for "failed"; the same through --integrator erk.
#include <gtest/gtest.h>

#include <filesystem>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

using test::CommandRun;
using test::CommandTest;
namespace fs = std::filesystem;

TEST_F(CommandTest, SimulateJsonSummaryIsTheLibrarysSection8Run) {
  const nlohmann::json json = test::parse(whipple("simulate --json"));
  const SimulationResult run = simulate(SimulationOptions{});  // the same defaults
  EXPECT_EQ(json.at("status"), "completed");
  EXPECT_EQ(json.at("steps"), run.summary.steps);
  // 17 significant digits: the printed numbers are the library's doubles exactly.
  EXPECT_EQ(json.at("t_end").get<double>(), run.summary.t_end);
  for (int i = 0; i < kCoordinateCount; ++i) {
    EXPECT_EQ(json.at("final").at(std::string(kCoordinateNames[i])).get<double>(), run.summary.final.q[i]);
  }
  for (const char* key : {"phi_dot", "delta_dot", "v"}) EXPECT_TRUE(json.at("initial").contains(key)) << key;
  EXPECT_EQ(json.at("final").at("v").get<double>(), run.summary.final.v);
  EXPECT_EQ(json.at("energy").at("max_relative_drift").get<double>(), run.summary.energy.max_relative_drift);
  for (const char* key : {"message", "max_holonomic_residual", "max_nonholonomic_residual", "cpu_seconds"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_TRUE(json.at("final").at("contact_forces").at("front").contains("normal"));
}

TEST_F(CommandTest, SimulateByTheExplicitPathIsTheLibrarysRun) {
  const nlohmann::json json = test::parse(whipple("simulate --integrator erk --json"));
  SimulationOptions options;
  options.integrator = Integrator::erk;
  const SimulationResult run = simulate(options);
  EXPECT_EQ(json.at("integrator"), "erk");
  EXPECT_EQ(json.at("note"), "");
  EXPECT_EQ(json.at("steps"), run.summary.steps);
  EXPECT_EQ(json.at("split_changes"), run.summary.split_changes);
  for (int i = 0; i < kCoordinateCount; ++i) {
    EXPECT_EQ(json.at("final").at(std::string(kCoordinateNames[i])).get<double>(), run.summary.final.q[i]);
  }
  const CommandRun refused = whipple("simulate --integrator rk4");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--integrator"), std::string::npos) << refused.err;
  EXPECT_TRUE(refused.out.empty());
}

TEST_F(CommandTest, SimulateCsvHasUnitsAndOneRowPerOutputTime) {
  const fs::path csv = dir_ / "run.csv";
  const CommandRun run = whipple("simulate --duration 1 --output-step 0.1 --csv " + csv.string());
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(test::read_file(csv));
  std::string header, line;
  std::getline(lines, header);
  std::vector<std::string> rows;
  while (std::getline(lines, line)) rows.push_back(line);
  EXPECT_EQ(rows.size(), 11u);  // t = 0, 0.1, ..., 1
  std::istringstream columns(header);
  std::string column;
  int count = 0;
  while (std::getline(columns, column, ',')) {
    ++count;
    EXPECT_NE(column.find(" ["), std::string::npos) << "no unit: " << column;
  }
  // t, 8 coordinates, 8 rates, v, 2 accelerations, 6 forces, 3 energies, 3 residuals, 3 torques
  EXPECT_EQ(count, 35);
  EXPECT_EQ(header.substr(0, 5), "t [s]");
  EXPECT_EQ(rows.back().substr(0, 2), "1,");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 3)  // out, err, run.csv
      << "a temporary file was left behind";
}

TEST_F(CommandTest, SimulateRefusesBadInput) {
  for (const char* arguments :
       {"simulate --duration -1", "simulate --rtol 0", "simulate --rtol -1e-9", "simulate --atol 0",
        "simulate --output-step 0", "simulate --speed nan", "simulate --lean 1.3",
        "simulate --lean 1.5 --steer 1 --fall-limit 1.56", "simulate --fall-limit 2", "simulate --max-steps 0",
        // The front wheel crosswise: at 4.6 m/s the rear normal force would be -1.5e8 N.
        "simulate --steer 1.6"}) {
    expect_bad_input(arguments);
  }
}

TEST_F(CommandTest, SimulateExitStatusIsZeroForPhysicalOutcomesAndThreeForAFailure) {
  const CommandRun completed = whipple("simulate --duration 0.5 --json");
  EXPECT_EQ(completed.status, 0) << completed.err;
  EXPECT_EQ(test::parse(completed).at("status"), "completed");
  // Falls over at 1 m/s from a lean of 0.5 rad: a physical outcome, status 0.
  const CommandRun fell = whipple("simulate --speed 1 --lean 0.5 --lean-rate 0 --json");
  EXPECT_EQ(fell.status, 0) << fell.err;
  EXPECT_EQ(test::parse(fell).at("status"), "fell");
  // The step budget runs out: "failed", status 3, the summary and the CSV still written.
  const fs::path csv = dir_ / "run.csv";
  const CommandRun failed = whipple("simulate --max-steps 50 --json --csv " + csv.string());
  EXPECT_EQ(failed.status, 3) << failed.err;
  const nlohmann::json summary = nlohmann::json::parse(failed.out);
  EXPECT_EQ(summary.at("status"), "failed");
  EXPECT_EQ(summary.at("message"), "took max_steps = 50 steps before t = 5 s");
  EXPECT_EQ(summary.at("steps"), 50);
  EXPECT_TRUE(fs::exists(csv));
  // The reason on stderr too, in one line, for scripts that read stderr.
  EXPECT_EQ(failed.err, "whipple: simulate: the run failed: took max_steps = 50 steps before t = 5 s\n");
  // The explicit path words the same failure alike (and IDA does not repeat it).
  const CommandRun erk = whipple("simulate --integrator erk --max-steps 5 --json");
  EXPECT_EQ(erk.status, 3) << erk.err;
  const nlohmann::json erk_summary = nlohmann::json::parse(erk.out);
  EXPECT_EQ(erk_summary.at("message"), "took max_steps = 5 steps before t = 5 s");
  EXPECT_EQ(erk_summary.at("integrator"), "erk");
  EXPECT_EQ(erk.err, "whipple: simulate: the run failed: took max_steps = 5 steps before t = 5 s\n");
  // A run that completed or fell writes nothing on stderr.
  EXPECT_EQ(completed.err, "");
  EXPECT_EQ(fell.err, "");
}

TEST_F(CommandTest, SimulateRefusesAZeroWheelRadiusAndWritesNoCsv) {
  const nlohmann::json params = test::parse(whipple("params --json"));
  nlohmann::json zero = params;
  // A rim of zero radius without spin inertia is a valid parameter set (the linear model
  // takes it) that the nonlinear model cannot represent.
  zero.at("parameters").at("rR").at("value") = 0.0;
  zero.at("parameters").at("IRyy").at("value") = 0.0;
  const fs::path bicycle = write("zero_radius.json", zero.dump());
  const fs::path csv = dir_ / "run.csv";
  expect_bad_input("simulate --bicycle " + bicycle.string() + " --csv " + csv.string());
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace
}  // namespace whipple
