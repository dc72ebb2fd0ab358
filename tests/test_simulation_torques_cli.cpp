// `whipple simulate` with applied torques: --steer-torque and --lean-torque as constants and
// --inputs as a table are each the library's run with the same input functions, to every
// digit; the JSON samples, the CSV and the text summary show the torques applied; a bad table
// or a torque given twice is refused with exit status 2 and one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

using test::CommandRun;
using test::CommandTest;
namespace fs = std::filesystem;

/// Every run below is `simulate --duration 1`: 1 s keeps the tests fast and passes the ramp's end.
constexpr const char* kRun = "simulate --duration 1 ";

InputFunction constant(double value) {
  return [value](double, const Vector8<double>&, const Vector8<double>&) { return value; };
}

/// The library's run of kRun with these inputs (the command's other options at their defaults).
SimulationResult library_run(InputFunction T_phi, InputFunction T_delta, InputFunction T_thetaR) {
  SimulationOptions options;
  options.duration = 1.0;
  options.T_phi = std::move(T_phi);
  options.T_delta = std::move(T_delta);
  options.T_thetaR = std::move(T_thetaR);
  return simulate(options);
}

/// The JSON's final sample and step count against the library's run. The JSON's 17 digits read
/// back as the library's doubles, so equal runs compare equal.
void expect_final_is(const nlohmann::json& json, const SimulationResult& run) {
  const TrajectorySample& end = run.summary.final;
  const nlohmann::json& final = json.at("final");
  EXPECT_EQ(json.at("status"), "completed");
  EXPECT_EQ(json.at("steps"), run.summary.steps);
  EXPECT_EQ(final.at("t").get<double>(), end.t);
  for (int i = 0; i < kCoordinateCount; ++i) {
    const std::string name(kCoordinateNames[i]);
    EXPECT_EQ(final.at(name).get<double>(), end.q[i]) << name;
    EXPECT_EQ(final.at(name + "_dot").get<double>(), end.u[i]) << name << "_dot";
  }
  const nlohmann::json& inputs = final.at("inputs");
  EXPECT_EQ(inputs.at("T_phi").get<double>(), end.inputs.T_phi);
  EXPECT_EQ(inputs.at("T_delta").get<double>(), end.inputs.T_delta);
  EXPECT_EQ(inputs.at("T_thetaR").get<double>(), end.inputs.T_thetaR);
  EXPECT_EQ(json.at("energy").at("final").get<double>(), run.summary.energy.final);
}

/// A ramp over the first half second, then held: T_thetaR 0 to 1 N m, T_delta 0 to 0.25 N m.
constexpr const char* kRamp = "t [s],T_thetaR [N m],T_delta [N m]\n0,0,0\n0.5,1,0.25\n";

/// The ramp's torques as the library's input functions. The table's interpolation,
/// 0 + (v1 - 0) ((t - 0) / 0.5), scales t by powers of two only, so it is these expressions
/// exactly: the same doubles at every t, and the same run to every digit.
double ramp_T_thetaR(double t) { return 2.0 * std::min(t, 0.5); }
double ramp_T_delta(double t) { return std::min(t, 0.5) / 2.0; }

TEST_F(CommandTest, SimulateSteerTorqueIsTheLibrarysRunWithThatConstantTorque) {
  const nlohmann::json json = test::parse(whipple(std::string(kRun) + "--steer-torque 0.5 --json"));
  expect_final_is(json, library_run({}, constant(0.5), {}));
  EXPECT_EQ(json.at("initial").at("inputs").at("T_delta").get<double>(), 0.5);
  EXPECT_EQ(json.at("final").at("inputs").at("T_delta").get<double>(), 0.5);
  EXPECT_EQ(json.at("final").at("inputs").at("T_phi").get<double>(), 0.0);
  // The torque was applied: the free run ends elsewhere.
  EXPECT_NE(json.at("final").at("delta").get<double>(), library_run({}, {}, {}).summary.final.q[kDelta]);
}

TEST_F(CommandTest, SimulateInputsWithAConstantColumnIsTheSteerTorqueBitForBit) {
  const fs::path inputs = write("constant.csv", "t,T_delta\n0,0.5\n0.4,0.5\n");
  nlohmann::json from_file = test::parse(whipple(std::string(kRun) + "--json --inputs " + inputs.string()));
  nlohmann::json constant = test::parse(whipple(std::string(kRun) + "--json --steer-torque 0.5"));
  from_file.erase("cpu_seconds");  // the one figure that is not the run's own
  constant.erase("cpu_seconds");
  EXPECT_EQ(from_file, constant);
}

TEST_F(CommandTest, SimulateARampFileIsTheLibrarysRunWithTheSameLinearInputs) {
  const fs::path inputs = write("ramp.csv", kRamp);
  const nlohmann::json json =
      test::parse(whipple(std::string(kRun) + "--json --lean-torque 0.1 --inputs " + inputs.string()));
  const auto of_time = [](double (*f)(double)) -> InputFunction {
    return [f](double t, const Vector8<double>&, const Vector8<double>&) { return f(t); };
  };
  expect_final_is(json, library_run(constant(0.1), of_time(ramp_T_delta), of_time(ramp_T_thetaR)));
  const nlohmann::json& held = json.at("final").at("inputs");  // at 1 s, after the last row
  EXPECT_EQ(held.at("T_phi").get<double>(), 0.1);
  EXPECT_EQ(held.at("T_delta").get<double>(), 0.25);
  EXPECT_EQ(held.at("T_thetaR").get<double>(), 1.0);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST_F(CommandTest, SimulateCsvHoldsTheTorquesAppliedAtEachSample) {
  const fs::path inputs = write("ramp.csv", kRamp);
  const fs::path csv = dir_ / "run.csv";
  const CommandRun run = whipple(std::string(kRun) + "--output-step 0.05 --lean-torque 0.1 --inputs " +
                                 inputs.string() + " --csv " + csv.string());
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(test::read_file(csv));
  std::string line;
  std::getline(lines, line);
  const std::vector<std::string> header = split(line);
  ASSERT_EQ(header.size(), 35u);
  // The torques are the last three columns, after those every earlier reader knows.
  EXPECT_EQ(header[32], "T_phi [N m]");
  EXPECT_EQ(header[33], "T_delta [N m]");
  EXPECT_EQ(header[34], "T_thetaR [N m]");
  std::size_t rows = 0;
  for (; std::getline(lines, line); ++rows) {
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    const std::optional<double> t = parse_number(cells[0]), T_phi = parse_number(cells[32]),
                                T_delta = parse_number(cells[33]), T_thetaR = parse_number(cells[34]);
    ASSERT_TRUE(t && T_phi && T_delta && T_thetaR) << line;
    // Every digit is written, and the sample's time reads back as the double the torques
    // were evaluated at: the applied values exactly.
    EXPECT_EQ(*T_phi, 0.1) << line;
    EXPECT_EQ(*T_delta, ramp_T_delta(*t)) << line;
    EXPECT_EQ(*T_thetaR, ramp_T_thetaR(*t)) << line;
  }
  EXPECT_EQ(rows, 21u);  // t = 0, 0.05, ..., 1
}

TEST_F(CommandTest, SimulateTextSummaryNamesTheInputsApplied) {
  const fs::path inputs = write("ramp.csv", kRamp);
  const CommandRun given = whipple(std::string(kRun) + "--lean-torque 0.1 --inputs " + inputs.string());
  ASSERT_EQ(given.status, 0) << given.err;
  const std::string line = "inputs: T_phi = 0.1 N m, T_delta from " + inputs.string() + ", T_thetaR from " +
                           inputs.string() + " (2 rows to t = 0.5 s, linear between rows, the last held after)\n";
  EXPECT_NE(given.out.find(line), std::string::npos) << given.out;
  const CommandRun constant = whipple(std::string(kRun) + "--steer-torque -0.25");
  EXPECT_NE(constant.out.find("inputs: T_delta = -0.25 N m\n"), std::string::npos) << constant.out;
  const CommandRun none = whipple(kRun);
  EXPECT_EQ(none.out.find("inputs:"), std::string::npos) << none.out;
}

TEST_F(CommandTest, SimulateRefusesAMalformedInputsFileNamingItsLine) {
  const fs::path inputs = write("bad.csv", "t,T_delta\n0,0\n0.3,1\n0.3,2\n");
  const fs::path csv = dir_ / "run.csv";
  const std::string arguments = std::string(kRun) + "--inputs " + inputs.string() + " --csv " + csv.string();
  expect_bad_input(arguments);
  EXPECT_EQ(whipple(arguments).err,
            "whipple: " + inputs.string() + ": line 4: t = 0.3 is not greater than the previous row's t = 0.3\n");
  EXPECT_FALSE(fs::exists(csv));
  const fs::path none = dir_ / "none.csv";
  expect_bad_input(std::string(kRun) + "--inputs " + none.string());
  EXPECT_EQ(whipple(std::string(kRun) + "--inputs " + none.string()).err,
            "whipple: " + none.string() + ": cannot read file (No such file or directory)\n");
}

TEST_F(CommandTest, SimulateRefusesATorqueGivenByAnOptionAndByTheInputsFile) {
  const fs::path ramp = write("ramp.csv", kRamp);
  const std::string steer_twice = std::string(kRun) + "--steer-torque 0.5 --inputs " + ramp.string();
  expect_bad_input(steer_twice);
  EXPECT_EQ(whipple(steer_twice).err, "whipple: --steer-torque and --inputs both give T_delta (" + ramp.string() +
                                          " has a T_delta column): give each torque once\n");
  const fs::path lean = write("lean.csv", "t,T_delta,T_phi\n0,0,0.1\n");
  const std::string lean_twice = std::string(kRun) + "--lean-torque 0.1 --inputs " + lean.string();
  expect_bad_input(lean_twice);
  EXPECT_NE(whipple(lean_twice).err.find("--lean-torque and --inputs both give T_phi"), std::string::npos);
  for (const char* torque : {"--steer-torque nan", "--lean-torque inf", "--steer-torque 1x"})
    expect_bad_input(std::string(kRun) + torque);
}

}  // namespace
}  // namespace whipple
