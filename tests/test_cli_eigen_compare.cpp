// `whipple eigen --bicycle B1,B2,...`: Figure 3 of several bicycles in one figure, each
// bicycle's document that of `eigen` alone, and the refusals.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"

namespace whipple::test {
namespace {

class EigenCompareCommand : public CommandTest {
 protected:
  std::string fisher() const { return (data_directory() / "bicycles" / "FisherBenchmark.txt").string(); }
};

TEST_F(EigenCompareCommand, FigureOfSeveralBicycles) {
  const fs::path folder = dir_ / "compare";
  const CommandRun run =
      whipple("eigen --bicycle benchmark," + fisher() + " --speeds 0:10:0.1 --figure " + folder.string());
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* file :
       {"eigenvalues_compare.png", "eigenvalues_compare.svg", "eigenvalues_compare_1.csv",
        "eigenvalues_compare_1_speeds.csv", "eigenvalues_compare_2.csv", "eigenvalues_compare_2_speeds.csv"})
    EXPECT_TRUE(fs::is_regular_file(folder / file)) << file;
  EXPECT_NE(run.out.find("figure: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("bicycle: benchmark"), std::string::npos);
  EXPECT_NE(run.out.find("bicycle: FisherBenchmark"), std::string::npos);
}

TEST_F(EigenCompareCommand, EachDocumentIsEigensAlone) {
  const nlohmann::json both = parse(whipple("eigen --json --bicycle simplified," + fisher() + " --speeds 0:6:1.5"));
  ASSERT_EQ(both["bicycles"].size(), 2u);
  // The same sweep of each bicycle, printed with 17 digits: equal documents.
  EXPECT_EQ(both["bicycles"][0], parse(whipple("eigen --json --bicycle simplified --speeds 0:6:1.5")));
  EXPECT_EQ(both["bicycles"][1], parse(whipple("eigen --json --bicycle " + fisher() + " --speeds 0:6:1.5")));
}

TEST_F(EigenCompareCommand, Refusals) {
  expect_bad_input("eigen --bicycle benchmark,simplified --speeds 0:10:1 --uncertainty");
  expect_bad_input("eigen --bicycle benchmark,simplified --speeds 0:10:1 --csv");
  expect_bad_input("eigen --bicycle benchmark,simplified --speed 5 --figure " + (dir_ / "f").string());
  expect_bad_input("eigen --bicycle benchmark, --speeds 0:10:1");
  expect_bad_input("eigen --bicycle benchmark,nothing.txt --speeds 0:10:1");
  EXPECT_FALSE(fs::exists(dir_ / "f"));
}

}  // namespace
}  // namespace whipple::test
