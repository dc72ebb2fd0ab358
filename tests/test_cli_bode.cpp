// `whipple bode`: its document's keys and shapes, its poles those of `whipple eigen` to the
// last bit, its polynomials' leading coefficients from `whipple matrices`, its CSV the same
// numbers as its JSON, the figure, and the refusals (exit 2, one line).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "whipple/common/installation.hpp"

namespace whipple::test {
namespace {

class BodeCommand : public CommandTest {};

TEST_F(BodeCommand, DocumentHasTheKeysAndShapes) {
  const CommandRun run = whipple("bode --speed 2,5 --frequencies 0.1:100:20 --json");
  ASSERT_EQ(run.status, 0) << run.err;
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(run.out);  // keys in the order printed
  std::vector<std::string> keys;
  for (const auto& item : doc.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"bicycle", "input", "output", "speeds", "frequencies", "magnitude_db",
                                            "phase_deg", "numerator", "denominator", "zeros", "poles"}));
  EXPECT_EQ(doc["input"], "T_delta");
  EXPECT_EQ(doc["output"], "phi");
  EXPECT_EQ(doc["speeds"], (std::vector<double>{2.0, 5.0}));
  ASSERT_EQ(doc["frequencies"].size(), 20u);
  EXPECT_EQ(doc["frequencies"][0], 0.1);  // the ends exactly as given
  EXPECT_EQ(doc["frequencies"][19], 100.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(doc["magnitude_db"][i].size(), 20u);
    EXPECT_EQ(doc["phase_deg"][i].size(), 20u);
    EXPECT_EQ(doc["numerator"][i].size(), 3u);    // degree 2: lean from steer torque
    EXPECT_EQ(doc["denominator"][i].size(), 5u);  // degree 4, (6.5)
    EXPECT_EQ(doc["zeros"][i].size(), 2u);
    EXPECT_EQ(doc["poles"][i].size(), 4u);
    for (const auto& z : doc["zeros"][i]) EXPECT_TRUE(z.contains("re") && z.contains("im"));
  }
}

TEST_F(BodeCommand, PolesAreEigensEigenvalues) {
  for (const char* bicycle : {"benchmark", "simplified"}) {
    for (const char* v : {"0", "3", "4.6", "-2"}) {
      const nlohmann::json bode = parse(whipple(std::string("bode --json --bicycle ") + bicycle + " --speed " + v));
      const nlohmann::json eigen = parse(whipple(std::string("eigen --json --bicycle ") + bicycle + " --speed " + v));
      ASSERT_EQ(bode["poles"][0].size(), 4u);
      for (int k = 0; k < 4; ++k) {
        // The same eigen-analysis, printed with 17 digits: the same doubles.
        EXPECT_EQ(bode["poles"][0][k]["re"], eigen["eigenvalues"][0][k]["re"]) << bicycle << " v = " << v;
        EXPECT_EQ(bode["poles"][0][k]["im"], eigen["eigenvalues"][0][k]["im"]) << bicycle << " v = " << v;
      }
    }
  }
}

TEST_F(BodeCommand, LeadingCoefficientsFromTheMassMatrix) {
  const nlohmann::json matrices = parse(whipple("matrices --json"));
  const auto M = matrices["M"].get<std::vector<std::vector<double>>>();
  // adj M: the s^2 part of adj P(s); its column j is input j's, its row the output's.
  const double adjugate[2][2] = {{M[1][1], -M[0][1]}, {-M[1][0], M[0][0]}};
  const char* inputs[] = {"T_phi", "T_delta"};
  const char* outputs[] = {"phi", "delta", "phi_dot", "delta_dot"};
  for (int j = 0; j < 2; ++j) {
    for (int o = 0; o < 4; ++o) {
      const nlohmann::json doc =
          parse(whipple(std::string("bode --json --speed 5 --input ") + inputs[j] + " --output " + outputs[o]));
      const auto numerator = doc["numerator"][0].get<std::vector<double>>();
      const auto denominator = doc["denominator"][0].get<std::vector<double>>();
      ASSERT_EQ(numerator.size(), o < 2 ? 3u : 4u) << inputs[j] << " -> " << outputs[o];
      EXPECT_EQ(numerator[0], adjugate[o % 2][j]);  // a copy of an entry of M, 17 digits: exact
      if (o >= 2) {
        EXPECT_EQ(numerator[3], 0.0);  // a rate: s times the coordinate's
      }
      ASSERT_EQ(denominator.size(), 5u);
      // det M: the library's product of the same doubles; 2 ulps allow the other rounding
      // order of the two products' difference.
      EXPECT_NEAR(denominator[0], M[0][0] * M[1][1] - M[0][1] * M[1][0], 2.0 * 2.2e-16 * denominator[0]);
    }
  }
}

TEST_F(BodeCommand, CsvHoldsTheJsonNumbers) {
  const std::string options = "bode --speed 1,4.6 --input T_phi --output delta_dot --frequencies 0.5:50:7";
  const nlohmann::json doc = parse(whipple(options + " --json"));
  const CommandRun csv = whipple(options + " --csv");
  ASSERT_EQ(csv.status, 0) << csv.err;
  std::istringstream lines(csv.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line,
            "omega [rad/s],magnitude at v = 1 m/s [dB],magnitude at v = 4.6 m/s [dB],phase at v = 1 m/s [deg],phase "
            "at v = 4.6 m/s [deg]");
  for (int k = 0; k < 7; ++k) {
    ASSERT_TRUE(std::getline(lines, line));
    std::vector<double> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(std::stod(cell));
    ASSERT_EQ(cells.size(), 5u);
    // Both print 17 significant digits: the same doubles.
    EXPECT_EQ(cells[0], doc["frequencies"][k].get<double>());
    for (int i = 0; i < 2; ++i) {
      EXPECT_EQ(cells[1 + i], doc["magnitude_db"][i][k].get<double>());
      EXPECT_EQ(cells[3 + i], doc["phase_deg"][i][k].get<double>());
    }
  }
}

TEST_F(BodeCommand, Figure) {
  const fs::path folder = dir_ / "bode";
  const CommandRun run = whipple("bode --speed 2,4,6 --figure " + folder.string());
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* file : {"bode_T_delta_phi.png", "bode_T_delta_phi.svg", "bode_T_delta_phi.csv"})
    EXPECT_TRUE(fs::is_regular_file(folder / file)) << file;
  EXPECT_NE(run.out.find("figure: "), std::string::npos) << run.out;
}

TEST_F(BodeCommand, Refusals) {
  expect_bad_input("bode");                                   // no speed
  expect_bad_input("bode --json");                            // no speed
  expect_bad_input("bode --speed 5 --input T_psi");           // unknown input
  expect_bad_input("bode --speed 5 --output psi");            // unknown output
  expect_bad_input("bode --speed 5 --frequencies 0:10:5");    // not positive
  expect_bad_input("bode --speed 5 --frequencies -1:10:5");   // not positive
  expect_bad_input("bode --speed 5 --frequencies 10:1:5");    // not increasing
  expect_bad_input("bode --speed 5 --frequencies 1:1:5");     // not increasing
  expect_bad_input("bode --speed 5 --frequencies 1:10:1");    // one frequency
  expect_bad_input("bode --speed 5 --frequencies 1:10");      // not A:B:N
  expect_bad_input("bode --speed 5 --frequencies 1:10:2.5");  // N not an integer
  expect_bad_input("bode --speed 5,nan");                     // not a finite speed
  expect_bad_input("bode --speed 5 --figure " + (dir_ / "f").string() + " --frequencies 1:0.5:3");
  EXPECT_FALSE(fs::exists(dir_ / "f"));
  const CommandRun run = whipple("bode --speed 5 --input T_psi");
  EXPECT_NE(run.err.find("--input: 'T_psi' is not T_phi or T_delta"), std::string::npos) << run.err;
  const CommandRun increasing = whipple("bode --speed 5 --frequencies 10:1:5");
  EXPECT_NE(increasing.err.find("must increase"), std::string::npos) << increasing.err;
}

}  // namespace
}  // namespace whipple::test
