// `whipple linearize` as other programs use it: the documented JSON layout, every number the
// library computes carried with 17 significant digits (so equal after parsing), and for bad
// input exit status 2, one line on stderr and nothing on stdout.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "linearization_expect.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple {
namespace {

using test::CommandTest;
using test::parse;

void expect_matrix(const nlohmann::json& json, const Eigen::MatrixXd& matrix, const std::string& name) {
  ASSERT_EQ(json.size(), static_cast<std::size_t>(matrix.rows())) << name;
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    ASSERT_EQ(json[i].size(), static_cast<std::size_t>(matrix.cols())) << name;
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) EXPECT_EQ(json[i][j].get<double>(), matrix(i, j)) << name;
  }
}

void expect_method(const nlohmann::json& json, const BicycleParameters& p, const std::vector<double>& speeds,
                   DifferentiationMethod method) {
  const validation::LinearizationCheck check = validation::check_linearization(p, speeds, method);
  expect_matrix(json["M"], check.numerical.fit.M, "M");
  expect_matrix(json["C1"], check.numerical.fit.C1, "C1");
  expect_matrix(json["K0"], check.numerical.fit.K0, "K0");
  expect_matrix(json["K2"], check.numerical.fit.K2, "K2");
  ASSERT_EQ(json["A"].size(), speeds.size());
  ASSERT_EQ(json["B"].size(), speeds.size());
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    expect_matrix(json["A"][i], check.numerical.state_spaces[i].A, "A");
    expect_matrix(json["B"][i], check.numerical.state_spaces[i].B, "B");
  }
  const nlohmann::json& digits = json["digits"];
  EXPECT_EQ(digits["M"].get<double>(), check.digits.M);
  EXPECT_EQ(digits["C1"].get<double>(), check.digits.C1);
  EXPECT_EQ(digits["K0"].get<double>(), check.digits.K0);
  EXPECT_EQ(digits["K2"].get<double>(), check.digits.K2);
  EXPECT_EQ(digits["eigenvalues"].get<double>(), check.digits.eigenvalues);
  EXPECT_GE(check.digits.min(), test::required_digits(method));
  EXPECT_EQ(json["fit_residual"].get<double>(), check.numerical.fit.relative_residual);
  EXPECT_LT(check.numerical.fit.relative_residual, test::kFitResidualLimit);
  EXPECT_EQ(json["max_coupling_to_ignorable"].get<double>(), check.numerical.max_coupling_to_ignorable);
  EXPECT_LT(check.numerical.max_coupling_to_ignorable, test::kCouplingLimit);
}

TEST_F(CommandTest, LinearizeJsonHasBothMethodsAtTheDefaultSpeeds) {
  const auto json = parse(whipple("linearize --json"));
  const ParameterSet bicycle = benchmark_bicycle();
  EXPECT_EQ(json["bicycle"], "benchmark");
  const std::vector<double> speeds = json["speeds"].get<std::vector<double>>();
  EXPECT_EQ(speeds, (std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));  // Table 2's
  const LinearModel analytic = linear_model(bicycle.values);
  expect_matrix(json["analytic"]["M"], analytic.M, "M");
  expect_matrix(json["analytic"]["C1"], analytic.C1, "C1");
  expect_matrix(json["analytic"]["K0"], analytic.K0, "K0");
  expect_matrix(json["analytic"]["K2"], analytic.K2, "K2");
  ASSERT_EQ(json["methods"].size(), 2u);
  expect_method(json["methods"]["ad"], bicycle.values, speeds, DifferentiationMethod::automatic);
  expect_method(json["methods"]["fd"], bicycle.values, speeds, DifferentiationMethod::finite_differences);
}

TEST_F(CommandTest, LinearizeRunsOneMethodAtTheGivenSpeeds) {
  const auto json = parse(whipple("linearize --bicycle simplified --speeds 0,4.6,-3 --method fd --json"));
  EXPECT_EQ(json["bicycle"], "simplified");
  const std::vector<double> speeds = {0, 4.6, -3};
  EXPECT_EQ(json["speeds"].get<std::vector<double>>(), speeds);
  ASSERT_EQ(json["methods"].size(), 1u);
  expect_method(json["methods"]["fd"], simplified_benchmark_bicycle().values, speeds,
                DifferentiationMethod::finite_differences);
}

TEST_F(CommandTest, LinearizeTextNamesBothMethods) {
  const test::CommandRun run = whipple("linearize --speeds 1,2");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find("automatic differentiation"), std::string::npos);
  EXPECT_NE(run.out.find("central differences"), std::string::npos);
}

TEST_F(CommandTest, LinearizeRefusesBadInput) {
  expect_bad_input("linearize --speeds 0");  // nothing separates C1 and K2
  expect_bad_input("linearize --speeds 0,0,-0");
  expect_bad_input("linearize --speeds 1,x");
  expect_bad_input("linearize --speeds 1,inf");
  expect_bad_input("linearize --speeds ''");
  expect_bad_input("linearize --method rk4");
  expect_bad_input("linearize --bicycle nowhere.txt");
  // The two-mass skate loads but has no wheels for the nonlinear model to roll on.
  const test::CommandRun skate =
      whipple("linearize --bicycle " + whipple::data_directory().string() + "/bicycles/TmsBenchmark.txt");
  EXPECT_EQ(skate.status, 2);
  EXPECT_NE(skate.err.find("TmsBenchmark"), std::string::npos) << skate.err;
  expect_bad_input("linearize --bicycle " + whipple::data_directory().string() + "/bicycles/TmsBenchmark.txt");
}

}  // namespace
}  // namespace whipple
