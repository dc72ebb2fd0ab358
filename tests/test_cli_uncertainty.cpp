// `whipple speeds` and `eigen` with --uncertainty and --samples: the numbers of the library to
// the last bit, the nominal values those of the plain commands, sigma 0 without sigmas, the
// same output for any number of threads, the figure, and the refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/uncertainty/first_order.hpp"

namespace whipple::test {
namespace {

std::string bicycle(const std::string& file) { return (data_directory() / "bicycles" / file).string(); }

class UncertaintyCommand : public CommandTest {};

TEST_F(UncertaintyCommand, FirstOrderSpeedsAreTheLibrarysWithThePlainValues) {
  const std::string fisher = bicycle("FisherBenchmark.txt");
  const nlohmann::json plain = parse(whipple("speeds --json --bicycle " + fisher));
  const nlohmann::json u = parse(whipple("speeds --json --uncertainty --bicycle " + fisher));
  const uncertainty::CriticalSpeedUncertainty reference = uncertainty::critical_speed_uncertainty(load_bicycle(fisher));
  EXPECT_EQ(u["method"], "first order");
  // JSON numbers are written with 17 digits: the same doubles.
  for (const char* name : {"v_d", "v_w", "v_c"}) EXPECT_EQ(u[name]["value"], plain[name]) << name;
  EXPECT_EQ(u["v_w"]["sigma"].get<double>(), reference.v_w->sigma);
  EXPECT_EQ(u["v_c"]["sigma"].get<double>(), reference.v_c->sigma);
  EXPECT_EQ(u["v_d"]["sigma"].get<double>(), reference.v_d->sigma);
  EXPECT_EQ(u["self_stable_range"][0], u["v_w"]);
  EXPECT_GT(reference.v_w->sigma, 0.0);
  const CommandRun text = whipple("speeds --uncertainty --bicycle " + fisher);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("v_w = "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" +/- "), std::string::npos) << text.out;
}

TEST_F(UncertaintyCommand, NoSigmasGiveZero) {
  // The two-mass skate's file has no +/- at all; the built-in benchmark has no sigmas.
  for (const std::string& spec : {bicycle("TmsBenchmark.txt"), std::string("benchmark")}) {
    const nlohmann::json u = parse(whipple("speeds --json --uncertainty --bicycle " + spec));
    for (const char* name : {"v_d", "v_w", "v_c"}) {
      if (!u[name].is_null()) {
        EXPECT_EQ(u[name]["sigma"].get<double>(), 0.0) << spec << " " << name;
      }
    }
    const nlohmann::json e = parse(whipple("eigen --json --uncertainty --speed 3 --bicycle " + spec));
    for (const nlohmann::json& root : e["eigenvalues"][0]) {
      EXPECT_EQ(root["re"]["sigma"].get<double>(), 0.0) << spec;
      EXPECT_EQ(root["im"]["sigma"].get<double>(), 0.0) << spec;
    }
  }
  const CommandRun text = whipple("speeds --uncertainty");
  EXPECT_NE(text.out.find("+/- 0 m/s"), std::string::npos) << text.out;
}

TEST_F(UncertaintyCommand, EigenvaluesCarryTheirModesAndPlainValues) {
  const std::string pista = bicycle("PistaBenchmark.txt");
  const nlohmann::json plain = parse(whipple("eigen --json --speeds 1:6:2.5 --bicycle " + pista));
  const nlohmann::json u = parse(whipple("eigen --json --uncertainty --speeds 1:6:2.5 --bicycle " + pista));
  ASSERT_EQ(u["eigenvalues"].size(), plain["eigenvalues"].size());
  for (std::size_t i = 0; i < plain["eigenvalues"].size(); ++i)
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_EQ(u["eigenvalues"][i][k]["re"]["value"], plain["eigenvalues"][i][k]["re"]);
      EXPECT_EQ(u["eigenvalues"][i][k]["im"]["value"], plain["eigenvalues"][i][k]["im"]);
      EXPECT_EQ(u["eigenvalues"][i][k]["mode"], plain["eigenvalues"][i][k]["mode"]);
    }
  const CommandRun csv = whipple("eigen --csv --uncertainty --speeds 1:6:2.5 --bicycle " + pista);
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.substr(0, csv.out.find('\n')),
            "v [m/s],re1 [1/s],sigma re1 [1/s],im1 [1/s],sigma im1 [1/s],mode1,re2 [1/s],sigma re2 [1/s],im2 "
            "[1/s],sigma im2 [1/s],mode2,re3 [1/s],sigma re3 [1/s],im3 [1/s],sigma im3 [1/s],mode3,re4 [1/s],sigma "
            "re4 [1/s],im4 [1/s],sigma im4 [1/s],mode4");
}

TEST_F(UncertaintyCommand, MonteCarloIsTheSameForAnyNumberOfThreads) {
  const std::string arguments = "--samples 200 --seed 9 --bicycle " + bicycle("FisherBenchmark.txt");
  const CommandRun one = whipple("speeds --json --threads 1 " + arguments);
  const CommandRun two = whipple("speeds --json --threads 2 " + arguments);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, two.out);
  const nlohmann::json mc = nlohmann::json::parse(one.out);
  EXPECT_EQ(mc["method"], "Monte Carlo");
  EXPECT_EQ(mc["samples"], 200);
  EXPECT_EQ(mc["seed"], 9);
  EXPECT_EQ(mc["accepted"].get<long>() + mc["rejected"].get<long>(), 200);
  EXPECT_LT(mc["v_w"]["quantiles"][0].get<double>(), mc["v_w"]["quantiles"][1].get<double>());
  const CommandRun eigen_one = whipple("eigen --csv --speeds 2:6:2 --threads 1 " + arguments);
  const CommandRun eigen_two = whipple("eigen --csv --speeds 2:6:2 --threads 2 " + arguments);
  ASSERT_EQ(eigen_one.status, 0) << eigen_one.err;
  EXPECT_EQ(eigen_one.out, eigen_two.out);
  const CommandRun text = whipple("speeds " + arguments);
  EXPECT_NE(text.out.find("95 % interval"), std::string::npos) << text.out;
}

TEST_F(UncertaintyCommand, FigureWithBands) {
  for (const char* method : {"--uncertainty", "--samples 100"}) {
    const fs::path folder = dir_ / (method[2] == 'u' ? "first" : "mc");
    const CommandRun run = whipple(std::string("eigen --speeds 0:10:0.1 ") + method + " --figure " + folder.string() +
                                   " --bicycle " + bicycle("FisherBenchmark.txt"));
    ASSERT_EQ(run.status, 0) << run.err;
    for (const char* file :
         {"eigenvalues_uncertainty.png", "eigenvalues_uncertainty.svg", "eigenvalues_uncertainty.csv",
          "eigenvalues_uncertainty_speeds.csv", "eigenvalues_uncertainty_bands.csv"})
      EXPECT_TRUE(fs::is_regular_file(folder / file)) << method << " " << file;
    EXPECT_NE(run.out.find("figure: "), std::string::npos) << run.out;
  }
}

TEST_F(UncertaintyCommand, RefusedOptions) {
  expect_bad_input("speeds --samples 1");
  expect_bad_input("speeds --uncertainty --samples 10");
  expect_bad_input("speeds --seed 3");
  expect_bad_input("speeds --uncertainty --threads 2");
  expect_bad_input("speeds --samples 10 --threads 0");
  expect_bad_input("eigen --speed 1 --figure " + (dir_ / "f").string());
  expect_bad_input("eigen --speeds 0:10:0.001 --samples 1000000");
  EXPECT_FALSE(fs::exists(dir_ / "f"));
}

}  // namespace
}  // namespace whipple::test
