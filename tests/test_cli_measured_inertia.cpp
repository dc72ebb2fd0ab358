// --accept-measured-inertia (app/bicycle_loading.hpp): the measured bicycles whose inertias
// break the triangle inequality (data/bicycles/README.md) are refused by default with the
// option named, and load with it: one warning line on stderr per body, the output on stdout
// unchanged in form, and the nonlinear model runs on them; a study keeps the waiver in its
// description.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

using test::CommandRun;
using test::CommandTest;

std::string measured(const std::string& file) { return (data_directory() / "bicycles" / file).string(); }

const std::string kBrowser = measured("BrowserBenchmark.txt");
const std::string kYellow = measured("YellowBenchmark.txt");
const std::string kEomState = " --coordinates 0,0,0,0.1,0.05,0,0 --speeds 0.5,-0.2,-13";
// A linear and a nonlinear command, each with the arguments it needs besides --bicycle.
const std::string kCommands[] = {"speeds --json", "eom --json" + kEomState};

TEST_F(CommandTest, MeasuredInertiaRefusedWithoutTheOptionNamingIt) {
  for (const std::string& file : {kBrowser, kYellow}) {
    for (const std::string& command : kCommands) {
      const std::string arguments = command + " --bicycle " + file;
      expect_bad_input(arguments);
      const CommandRun run = whipple(arguments);
      EXPECT_EQ(run.err.rfind("whipple: " + file + ": ", 0), 0u) << run.err;
      EXPECT_NE(run.err.find("no principal moment of inertia may exceed the sum of the other two"), std::string::npos)
          << run.err;
      EXPECT_NE(run.err.find("--accept-measured-inertia"), std::string::npos) << run.err;
    }
  }
}

TEST_F(CommandTest, MeasuredInertiaAcceptedWithOneWarningPerBody) {
  const std::pair<std::string, std::string> bicycles[] = {{kBrowser, "rear frame B (IBxx, IByy, IBzz, IBxz)"},
                                                          {kYellow, "front frame H (IHxx, IHyy, IHzz, IHxz)"}};
  for (const auto& [file, body] : bicycles) {
    for (const std::string& command : kCommands) {
      const CommandRun run = whipple(command + " --accept-measured-inertia --bicycle " + file);
      ASSERT_EQ(run.status, 0) << command << ": " << run.err;
      EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "not one line: " << run.err;
      EXPECT_EQ(run.err.rfind("whipple: warning: " + file + ": " + body + ": principal moments ", 0), 0u) << run.err;
      EXPECT_NE(run.err.find("standard deviations of the uncertainties); accepted by --accept-measured-inertia\n"),
                std::string::npos)
          << run.err;
      EXPECT_TRUE(nlohmann::json::parse(run.out).is_object()) << run.out;  // stdout is the JSON alone
    }
  }
}

TEST_F(CommandTest, MeasuredInertiaStudyRefusedWithoutTheWaiverAndRunWithIt) {
  const std::string runs = " --speed 4,5 --lean-rate 0.5 --max-duration 1 --no-plot --output ";
  const std::string refused = "study --bicycle " + kBrowser + runs + (dir_ / "refused").string();
  expect_bad_input(refused);
  const std::string refusal = whipple(refused).err;
  EXPECT_NE(refusal.find("no principal moment of inertia may exceed the sum of the other two"), std::string::npos)
      << refusal;
  EXPECT_NE(refusal.find("--accept-measured-inertia"), std::string::npos) << refusal;

  // The progress meter shares stderr: the warning is its first line, and the only warning.
  const std::string warning =
      "whipple: warning: BrowserBenchmark: rear frame B (IBxx, IByy, IBzz, IBxz): principal moments ";
  const std::string folder = (dir_ / "study").string();
  const CommandRun run = whipple("study --accept-measured-inertia --bicycle " + kBrowser + runs + folder);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("failed 0"), std::string::npos) << run.out;
  EXPECT_EQ(run.err.rfind(warning, 0), 0u) << run.err;
  EXPECT_NE(run.err.find("; accepted by --accept-measured-inertia\n"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("whipple: warning:", 1), std::string::npos) << run.err;

  // The waiver is part of the stored description: resuming needs no option, and says why the
  // bicycle is let through.
  const CommandRun resumed = whipple("study --resume --no-plot --output " + folder);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("0 rows"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.err.find("; accepted by \"accept_measured_inertia\"\n"), std::string::npos) << resumed.err;

  const std::string description = write("study.json", "{\"bicycle\": \"" + kBrowser + "\"}").string();
  expect_bad_input("study " + description + " --accept-measured-inertia --output " + (dir_ / "file").string());
  EXPECT_NE(whipple("study " + description + " --accept-measured-inertia --output " + (dir_ / "file").string())
                .err.find("exclude each other"),
            std::string::npos);
}

TEST_F(CommandTest, MeasuredInertiaOptionIsSilentForARigidBicycle) {
  const CommandRun run = whipple("eom --accept-measured-inertia" + kEomState);
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST_F(CommandTest, MeasuredInertiaSimulates) {
  // A second of the section 8 start on Browser: the command's run is the library's to every
  // digit (17 significant digits in the JSON), and energy is conserved as for any bicycle (the
  // whole 5 s run by IDA at the default tolerances drifts by 3.0e-10 relative on the benchmark,
  // 3.7e-10 on Fisher, 4.2e-10 on Browser): 1e-8 leaves room for rounding on other machines,
  // while a model broken by the inertia would drift by orders more.
  const CommandRun run = whipple("simulate --json --duration 1 --accept-measured-inertia --bicycle " + kBrowser);
  const nlohmann::json json = test::parse(run);
  EXPECT_EQ(json.at("status"), "completed");
  SimulationOptions options;
  options.bicycle = load_bicycle(kBrowser, {.accept_measured_inertia = true}).values;
  options.duration = 1.0;
  const SimulationResult library = simulate(options);
  EXPECT_EQ(json.at("steps"), library.summary.steps);
  EXPECT_EQ(json.at("final").at("phi").get<double>(), library.summary.final.q[kPhi]);
  EXPECT_LT(json.at("energy").at("max_relative_drift").get<double>(), 1e-8);
}

TEST_F(CommandTest, MassMatrixSingularOnTheAllowedMotionsIsRefusedNamingTheBicycle) {
  // What the waiver keeps (tensors positive semidefinite) leaves the nonlinear mass matrix
  // positive definite on the allowed motions as long as each motion moves some mass; here it
  // does not: the only mass is a point at the rear contact (xB = zB = 0), which leaning about
  // the contact line does not move while the steer, and so the pitch, is zero (the starts
  // below: the section 8 start, the upright state). A valid parameter set that the nonlinear
  // commands refuse with a named error rather than a NaN. (With steer, the pitch lifts the point
  // off the line and the lean carries a little kinetic energy: the model is then regular, if
  // ill-conditioned.)
  std::string text;
  for (const char* line :
       {"w = 1",    "c = 0.08", "lam = 0.3", "g = 9.81", "rR = 0.3",  "mR = 0",   "IRxx = 0", "IRyy = 0",  "xB = 0",
        "zB = 0",   "mB = 1",   "IBxx = 0",  "IByy = 0", "IBzz = 0",  "IBxz = 0", "xH = 0.9", "zH = -0.7", "mH = 0",
        "IHxx = 0", "IHyy = 0", "IHzz = 0",  "IHxz = 0", "rF = 0.35", "mF = 0",   "IFxx = 0", "IFyy = 0"})
    text += std::string(line) + "\n";
  const std::string file = write("PointAtContact.txt", text).string();
  const std::string commands[] = {"simulate", "simulate --integrator erk",
                                  "eom --coordinates 0,0,0,0.1,0,0,0 --speeds 0.5,0,-13", "linearize"};
  for (const std::string& command : commands) {
    const std::string arguments = command + " --bicycle " + file;
    expect_bad_input(arguments);
    EXPECT_EQ(whipple(arguments).err,
              "whipple: PointAtContact: the nonlinear model needs every motion that the constraints allow to carry "
              "kinetic energy: the mass matrix is singular on them for this bicycle\n")
        << command;
  }
}

TEST_F(CommandTest, MeasuredInertiaOptionInTheHelp) {
  for (const std::string command :
       {"params", "matrices", "eigen", "speeds", "simulate", "eom", "linearize", "turn", "turns", "study"}) {
    const CommandRun run = whipple(command + " --help");
    EXPECT_EQ(run.status, 0);
    EXPECT_NE(run.out.find("--accept-measured-inertia"), std::string::npos) << command << ": " << run.out;
  }
}

}  // namespace
}  // namespace whipple
