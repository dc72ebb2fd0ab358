// --bicycle with a measured bicycle of whipple's data by name (docs/cli.md, "Common to every
// subcommand"): the same output as the file's path, and a one-line refusal of an unknown name.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/load_bicycle.hpp"

namespace {

using whipple::test::CommandRun;
using whipple::test::CommandTest;

TEST_F(CommandTest, BicycleByNameGivesWhatItsFileGives) {
  const std::string fisher = (whipple::data_directory() / "bicycles" / "FisherBenchmark.txt").string();
  // Every command loads --bicycle through the one function; these cover the linear commands'
  // text and JSON outputs, byte for byte (the same code on the same doubles).
  for (const std::string command : {"speeds --json", "speeds", "params --json", "eigen --speed 5 --json"}) {
    const CommandRun by_path = whipple(command + " --bicycle " + fisher);
    ASSERT_EQ(by_path.status, 0) << by_path.err;
    for (const std::string name : {"Fisher", "FisherBenchmark"}) {
      const CommandRun by_name = whipple(command + " --bicycle " + name);
      ASSERT_EQ(by_name.status, 0) << by_name.err;
      EXPECT_EQ(by_name.out, by_path.out) << command << " --bicycle " << name;
    }
  }
}

TEST_F(CommandTest, UnknownBicycleNameIsOneLineListingTheNames) {
  for (const std::string spec : {"fisher", "Fischer"}) {
    expect_bad_input("speeds --bicycle " + spec);
    const CommandRun run = whipple("speeds --bicycle " + spec);
    for (const std::string& name : whipple::data_bicycle_names())
      EXPECT_NE(run.err.find(name), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find("did you mean 'Fisher'?") != std::string::npos, spec == "fisher") << run.err;
  }
}

}  // namespace
