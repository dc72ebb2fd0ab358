// Input tables of applied torques (whipple/simulation/input_table.hpp): the header's forms, the
// interpolation exact at and between rows and held after the last, every rule of the text
// refused with its one line, the file reader's errors, and the samples of a run recording the
// torques applied.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "whipple/simulation/input_table.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTableSource = "inputs.csv";

double at(const InputFunction& input, double t) { return input(t, Vector8<double>::Zero(), Vector8<double>::Zero()); }

/// The message of the InputTableError that `read` throws, or "not refused".
template <class Read>
std::string refusal(Read read) {
  try {
    read();
  } catch (const InputTableError& error) {
    return error.what();
  }
  return "not refused";
}

std::string text_refusal(const std::string& text) {
  return refusal([&] { parse_input_table(text, kTableSource); });
}

TEST(InputTable, HeaderNamesMayCarryTheirUnitsAndComeInAnyOrderAfterT) {
  const InputTable bare = parse_input_table("t,T_thetaR,T_delta,T_phi\n0,1,2,3\n", kTableSource);
  EXPECT_EQ(bare.t, std::vector<double>{0.0});
  EXPECT_EQ(bare.values[kTPhi], std::vector<double>{3.0});
  EXPECT_EQ(bare.values[kTDelta], std::vector<double>{2.0});
  EXPECT_EQ(bare.values[kTThetaR], std::vector<double>{1.0});
  // whipple's own CSV headers; spaces around fields, CRLF line ends and blank lines ignored.
  const InputTable units = parse_input_table("\n t [s] , T_delta [N m]\r\n-1, 0.5\r\n\r\n 0 ,+2 \r\n\n", kTableSource);
  EXPECT_EQ(units.t, (std::vector<double>{-1.0, 0.0}));
  EXPECT_EQ(units.values[kTDelta], (std::vector<double>{0.5, 2.0}));
  EXPECT_FALSE(units.has(kTPhi));
  EXPECT_FALSE(units.has(kTThetaR));
}

TEST(InputTable, InterpolationIsExactAtAndBetweenRows) {
  // Dyadic times and values: the interpolated values below are doubles, so exact.
  const InputTable table = parse_input_table("t,T_delta\n-0.5,4\n0,1\n0.5,2\n2,-1\n", kTableSource);
  const InputFunction T_delta = interpolated_input(table, kTDelta);
  EXPECT_EQ(at(T_delta, -0.5), 4.0);
  EXPECT_EQ(at(T_delta, 0.0), 1.0);
  EXPECT_EQ(at(T_delta, 0.5), 2.0);
  EXPECT_EQ(at(T_delta, 2.0), -1.0);
  EXPECT_EQ(at(T_delta, -0.25), 2.5);
  EXPECT_EQ(at(T_delta, 0.25), 1.5);
  EXPECT_EQ(at(T_delta, 0.125), 1.25);
  EXPECT_EQ(at(T_delta, 1.25), 0.5);
  EXPECT_EQ(at(T_delta, 1.0), 1.0);
}

TEST(InputTable, TheLastRowIsHeldAfterItAndTheFirstBeforeIt) {
  const InputTable table = parse_input_table("t,T_delta,T_phi\n-1,3,0\n1,5,0.1\n", kTableSource);
  const InputFunction T_delta = interpolated_input(table, kTDelta), T_phi = interpolated_input(table, kTPhi);
  for (const double t : {1.0, 1.5, 10.0, 1e9}) {
    EXPECT_EQ(at(T_delta, t), 5.0) << t;
    EXPECT_EQ(at(T_phi, t), 0.1) << t;
  }
  for (const double t : {-1.0, -2.0, -1e9}) EXPECT_EQ(at(T_delta, t), 3.0) << t;
}

TEST(InputTable, AConstantColumnIsThatConstantBitForBitAndOneRowIsAConstant) {
  const InputTable table = parse_input_table("t,T_delta\n0,0.1\n0.3,0.1\n0.7,0.1\n", kTableSource);
  const InputFunction T_delta = interpolated_input(table, kTDelta);
  for (const double t : {0.0, 0.05, 0.3, 0.4142, 0.7, 3.0}) EXPECT_EQ(at(T_delta, t), 0.1) << t;
  const InputFunction one_row = interpolated_input(parse_input_table("t,T_delta\n0,-0.25\n", kTableSource), kTDelta);
  for (const double t : {-1.0, 0.0, 2.0}) EXPECT_EQ(at(one_row, t), -0.25) << t;
}

TEST(InputTable, EachRuleIsRefusedWithOneLineNamingTheFileTheLineAndTheRule) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "inputs.csv: the file is empty (a table has a header row naming t and T_delta, then rows)"},
      {"\n \r\n\t\n", "inputs.csv: the file is empty (a table has a header row naming t and T_delta, then rows)"},
      {"t,T_delta\n", "inputs.csv: line 1: the header is followed by no row"},
      {"\nt,T_delta\n\n", "inputs.csv: line 2: the header is followed by no row"},
      {"t,T_steer\n0,1\n",
       "inputs.csv: line 1: unknown column 'T_steer' (the columns are t, T_phi, T_delta, T_thetaR)"},
      {"t,T_delta,T_delta [N m]\n0,1,1\n", "inputs.csv: line 1: the column T_delta appears twice"},
      {"t,T_delta,t\n0,1,0\n", "inputs.csv: line 1: the column t appears twice"},
      {"T_delta,t\n1,0\n", "inputs.csv: line 1: the first column must be t, not 'T_delta'"},
      {"t,T_phi\n0,1\n",
       "inputs.csv: line 1: no T_delta column (a table has t and T_delta, and T_phi and T_thetaR if wanted)"},
      {"t,,T_delta\n0,1,1\n", "inputs.csv: line 1: column 2 has no name"},
      {"t [ms],T_delta\n0,1\n", "inputs.csv: line 1: column 't [ms]': the unit of t must be [s] or none"},
      {"t,T_delta [Nm]\n0,1\n", "inputs.csv: line 1: column 'T_delta [Nm]': the unit of T_delta must be [N m] or none"},
      {"t [s,T_delta\n0,1\n", "inputs.csv: line 1: column 't [s' is not NAME or NAME [UNIT]"},
      {"t,T_delta\n0,1\n1,2,3\n", "inputs.csv: line 3: 3 fields, but the header has 2"},
      {"t,T_delta,T_phi\n0,1\n", "inputs.csv: line 2: 2 fields, but the header has 3"},
      {"t,T_delta\n0,abc\n", "inputs.csv: line 2: T_delta = 'abc' is not a finite number"},
      {"t,T_delta\n0,\n", "inputs.csv: line 2: T_delta = '' is not a finite number"},
      {"t,T_delta\n0,nan\n", "inputs.csv: line 2: T_delta = 'nan' is not a finite number"},
      {"t,T_delta,T_thetaR\n0,1,-inf\n", "inputs.csv: line 2: T_thetaR = '-inf' is not a finite number"},
      {"t,T_delta\n1e999,1\n", "inputs.csv: line 2: t = '1e999' is not a finite number"},
      {"t,T_delta\n0,1.0x\n", "inputs.csv: line 2: T_delta = '1.0x' is not a finite number"},
      {"t,T_delta\n0.1,1\n",
       "inputs.csv: line 2: the first row's t = 0.1 must be 0 or less (the table covers the start of the run)"},
      {"t,T_delta\n0,1\n0.1,1\n\n0.3,2\n0.2,2\n",
       "inputs.csv: line 6: t = 0.2 is not greater than the previous row's t = 0.3"},
      {"t,T_delta\n0,0\n0.3,1\n0.3,2\n", "inputs.csv: line 4: t = 0.3 is not greater than the previous row's t = 0.3"},
      // A control character in the file is escaped in the message, which stays one line.
      {"t,T_delta\n0,1\x01\n", "inputs.csv: line 2: T_delta = '1\\x01' is not a finite number"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(text_refusal(text), message) << text;
}

class InputTableFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("whipple_input_table_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(InputTableFile, IsReadAsItsTextAndNamedInItsMessages) {
  const fs::path path = dir_ / "ramp.csv";
  std::ofstream(path) << "t [s],T_delta [N m]\n0,0\n2,1\n";
  const InputTable table = read_input_table(path);
  EXPECT_EQ(table.t, (std::vector<double>{0.0, 2.0}));
  EXPECT_EQ(table.values[kTDelta], (std::vector<double>{0.0, 1.0}));

  std::ofstream(path) << "t,T_delta\n0,1\n-1,1\n";
  const std::string source = path.string();
  const auto message = [](const fs::path& file) { return refusal([&] { read_input_table(file); }); };
  EXPECT_EQ(message(path), source + ": line 3: t = -1 is not greater than the previous row's t = 0");
  EXPECT_EQ(message(dir_ / "none.csv"),
            (dir_ / "none.csv").string() + ": cannot read file (No such file or directory)");
  EXPECT_EQ(message(dir_), dir_.string() + ": cannot read file (a directory)");
}

TEST(InputTable, AnInterpolationOfABrokenTableIsRefused) {
  InputTable table;
  table.t = {0.0, 1.0};
  table.values[kTDelta] = {1.0, 2.0};
  EXPECT_THROW(interpolated_input(table, kTPhi), InputTableError);  // no such column
  table.values[kTPhi] = {1.0};
  EXPECT_THROW(interpolated_input(table, kTPhi), InputTableError);  // one value for two times
  table.t = {1.0, 1.0};
  EXPECT_THROW(interpolated_input(table, kTDelta), InputTableError);  // times not increasing
}

TEST(InputTable, EverySampleOfARunRecordsTheTorquesApplied) {
  const InputTable table = parse_input_table("t,T_delta,T_thetaR\n0,0,1\n0.25,0.5,1\n", kTableSource);
  for (const Integrator integrator : {Integrator::ida, Integrator::erk}) {
    SimulationOptions options;
    options.duration = 0.5;
    options.integrator = integrator;
    options.T_delta = interpolated_input(table, kTDelta);
    options.T_thetaR = interpolated_input(table, kTThetaR);
    // A torque of the state as well as of time: the sample's own state is the one recorded.
    options.T_phi = [](double, const Vector8<double>& q, const Vector8<double>&) { return -0.1 * q[kPhi]; };
    const SimulationResult run = simulate(options);
    ASSERT_EQ(run.summary.status, SimulationStatus::completed) << run.summary.message;
    ASSERT_EQ(run.trajectory.size(), 51u);
    for (const TrajectorySample& s : run.trajectory) {
      // The same functions at the same arguments: the same doubles.
      EXPECT_EQ(s.inputs.T_delta, at(options.T_delta, s.t)) << s.t;
      EXPECT_EQ(s.inputs.T_thetaR, 1.0) << s.t;
      EXPECT_EQ(s.inputs.T_phi, -0.1 * s.q[kPhi]) << s.t;
    }
    EXPECT_EQ(run.summary.final.inputs.T_delta, 0.5);  // held after the last row, 0.25 s
  }
}

}  // namespace
}  // namespace whipple
