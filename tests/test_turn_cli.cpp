// `whipple turn` and `whipple turns` as other programs use them: every number of a turn the
// library's find_turns / steady_turn result to the last digit (17 significant digits in the
// JSON), no turn reported with its reason and exit status 0, bad input refused with exit
// status 2 and one line, and every row of the families' CSV a steady turn of the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "nonlinear_bicycles.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/turn_equations.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

using test::CommandRun;
using test::CommandTest;
using test::parse;
namespace fs = std::filesystem;

void expect_complex(const nlohmann::json& json, std::complex<double> z) {
  EXPECT_EQ(json.at("re").get<double>(), z.real());
  EXPECT_EQ(json.at("im").get<double>(), z.imag());
}

void expect_force(const nlohmann::json& json, const WheelContactForce<double>& F) {
  EXPECT_EQ(json.at("longitudinal").get<double>(), F.longitudinal);
  EXPECT_EQ(json.at("lateral").get<double>(), F.lateral);
  EXPECT_EQ(json.at("normal").get<double>(), F.normal);
}

/// Every number of `turn` in its JSON, exactly: 17 significant digits round-trip a double.
void expect_turn(const nlohmann::json& json, const SteadyTurn& turn) {
  EXPECT_EQ(json.at("phi").get<double>(), turn.phi);
  EXPECT_EQ(json.at("delta").get<double>(), turn.delta);
  EXPECT_EQ(json.at("theta_B").get<double>(), turn.theta_B);
  EXPECT_EQ(json.at("v").get<double>(), turn.v);
  EXPECT_EQ(json.at("theta_R_dot").get<double>(), turn.theta_R_dot);
  EXPECT_EQ(json.at("theta_F_dot").get<double>(), turn.theta_F_dot);
  EXPECT_EQ(json.at("psi_dot").get<double>(), turn.psi_dot);
  if (std::isinf(turn.radius)) {
    EXPECT_TRUE(json.at("radius").is_null());  // straight running: JSON has no infinity
  } else {
    EXPECT_EQ(json.at("radius").get<double>(), turn.radius);
  }
  EXPECT_EQ(json.at("T_delta").get<double>(), turn.T_delta);
  expect_force(json.at("contact_forces").at("rear"), turn.contact_forces.rear);
  expect_force(json.at("contact_forces").at("front"), turn.contact_forces.front);
  EXPECT_EQ(json.at("accelerations").at("phi_ddot").get<double>(), turn.accelerations[0]);
  EXPECT_EQ(json.at("accelerations").at("delta_ddot").get<double>(), turn.accelerations[1]);
  EXPECT_EQ(json.at("accelerations").at("theta_R_ddot").get<double>(), turn.accelerations[2]);
  expect_complex(json.at("family_eigenvalue"), turn.stability.family_eigenvalue);
  EXPECT_EQ(json.at("family_alignment").get<double>(), turn.stability.family_alignment);
  ASSERT_EQ(json.at("eigenvalues").size(), 4u);
  for (int k = 0; k < 4; ++k) expect_complex(json.at("eigenvalues")[k], turn.stability.eigenvalues[k]);
  EXPECT_EQ(json.at("stable").get<bool>(), turn.stability.stable);
  EXPECT_EQ(json.at("on_the_ground").get<bool>(), turn.on_the_ground);
}

void expect_search(const nlohmann::json& json, const TurnSearch& search) {
  ASSERT_EQ(json.at("turns").size(), search.turns.size());
  for (std::size_t i = 0; i < search.turns.size(); ++i) expect_turn(json.at("turns")[i], search.turns[i]);
  EXPECT_EQ(json.at("no_turn_reason"), search.no_turn_reason);
}

TEST_F(CommandTest, TurnAtLeanAndSteerIsTheLibrarysTurn) {
  const nlohmann::json json = parse(whipple("turn --lean 0.2 --steer 0.05 --json"));
  EXPECT_EQ(json.at("bicycle"), "benchmark");
  EXPECT_EQ(json.at("method"), "ad");
  EXPECT_EQ(json.at("given"), (nlohmann::json{{"phi", 0.2}, {"delta", 0.05}}));
  const TurnSearch search = find_turns(test::benchmark_model(), {0.2, 0.05, std::nullopt, std::nullopt});
  ASSERT_EQ(search.turns.size(), 1u);
  expect_search(json, search);
  EXPECT_EQ(json.at("no_turn_reason"), "");
}

TEST_F(CommandTest, TurnByFiniteDifferencesIsSteadyTurnsByThatMethod) {
  const nlohmann::json json = parse(whipple("turn --lean 0.2 --steer 0.05 --method fd --json"));
  EXPECT_EQ(json.at("method"), "fd");
  const SteadyTurn ad = find_turns(test::benchmark_model(), {0.2, 0.05, std::nullopt, std::nullopt}).turns.at(0);
  const SteadyTurn fd = steady_turn(test::benchmark_model(), ad.phi, ad.delta, ad.v, ad.T_delta,
                                    DifferentiationMethod::finite_differences);
  ASSERT_EQ(json.at("turns").size(), 1u);
  expect_turn(json.at("turns")[0], fd);
}

TEST_F(CommandTest, TurnWithOneAngleListsEveryTurnTheSearchFinds) {
  const nlohmann::json json = parse(whipple("turn --bicycle simplified --lean 0.3 --steer-torque 0 --json"));
  EXPECT_EQ(json.at("bicycle"), "simplified");
  EXPECT_EQ(json.at("given"), (nlohmann::json{{"phi", 0.3}, {"T_delta", 0.0}}));
  const WhippleModel model(simplified_benchmark_bicycle().values);
  expect_search(json, find_turns(model, {0.3, std::nullopt, std::nullopt, 0.0}));
  const nlohmann::json at_speed = parse(whipple("turn --steer 0.1 --speed 4 --json"));
  expect_search(at_speed, find_turns(test::benchmark_model(), {std::nullopt, 0.1, 4.0, std::nullopt}));
}

TEST_F(CommandTest, StraightRunningHasItsInfiniteRadiusWrittenNull) {
  const nlohmann::json json = parse(whipple("turn --steer 0 --speed 5 --json"));
  const TurnSearch search = find_turns(test::benchmark_model(), {std::nullopt, 0.0, 5.0, std::nullopt});
  ASSERT_EQ(search.turns.size(), 1u);
  ASSERT_TRUE(std::isinf(search.turns[0].radius));
  expect_search(json, search);
}

TEST_F(CommandTest, TurnTextHasEveryQuantityWithItsUnit) {
  const CommandRun run = whipple("turn --lean 0.2 --steer 0.05");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* text : {"bicycle: benchmark", "given: lean phi = 0.2 rad, steer delta = 0.05 rad",
                           "steady turn 1 of 1:", "forward speed v", "m/s", "radius", "steer torque T_delta", "N m",
                           "contact forces [N]", "eigenvalues [1/s]", "family eigenvalue", "stable: "}) {
    EXPECT_NE(run.out.find(text), std::string::npos) << text << "\n" << run.out;
  }
}

TEST_F(CommandTest, NoTurnIsReportedWithItsReason) {
  // Lean and steer of opposite signs: the turn would need v^2 < 0 (turn_search.hpp).
  const TurnSearch search = find_turns(test::benchmark_model(), {0.2, -0.05, std::nullopt, std::nullopt});
  ASSERT_TRUE(search.turns.empty());
  const nlohmann::json json = parse(whipple("turn --lean 0.2 --steer -0.05 --json"));
  EXPECT_EQ(json.at("turns"), nlohmann::json::array());
  EXPECT_EQ(json.at("no_turn_reason"), search.no_turn_reason);
  EXPECT_NE(search.no_turn_reason.find("below zero"), std::string::npos) << search.no_turn_reason;
  const CommandRun text = whipple("turn --lean 0.2 --steer -0.05");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find(search.no_turn_reason), std::string::npos) << text.out;
  EXPECT_TRUE(text.err.empty()) << text.err;
}

TEST_F(CommandTest, TurnRefusesBadInputWithOneLine) {
  for (const char* arguments :
       {"turn --lean 0.2", "turn --speed 5", "turn", "turn --lean 0.2 --steer 0.05 --speed 5",
        "turn --speed 5 --steer-torque 0", "turn --lean nan --steer 0.1", "turn --lean 0.1 --speed inf",
        "turn --lean 1.6 --speed 5", "turn --steer 4 --speed 5",
        "turn --lean 0.2 --steer 0.05 --bicycle penny-farthing", "turn --lean 0.2 --steer 0.05 --method cd",
        "turn --lean 1.5 --steer 1.6"}) {  // the front wheel cannot touch the ground
    expect_bad_input(arguments);
  }
  // The library's message, with the option that gave the quantity.
  const CommandRun lean = whipple("turn --lean 1.6 --speed 5");
  EXPECT_EQ(lean.err.rfind("whipple: turn --lean: lean phi = 1.6", 0), 0u) << lean.err;
  const CommandRun three = whipple("turn --lean 0.2 --steer 0.05 --speed 5");
  EXPECT_EQ(three.err.rfind("whipple: turn: ", 0), 0u) << three.err;
}

TEST_F(CommandTest, TurnsNeedsExactlyOneOfHandsFreeAndSpeed) {
  expect_bad_input("turns");
  expect_bad_input("turns --hands-free --speed 5");
  expect_bad_input("turns --speed 5 --max-speed 10");
  expect_bad_input("turns --hands-free --step 0");
}

// With the speed held: every turn's eigenvalues and stability the library's
// speed_held_stability to the last digit, its T_thetaR, no family eigenvalue.
TEST_F(CommandTest, TurnWithTheSpeedHeldIsTheLibrarysSpeedHeldLinearization) {
  const nlohmann::json json = parse(whipple("turn --lean 0.1 --speed 5 --held speed --json"));
  EXPECT_EQ(json.at("held"), "speed");
  const TurnSearch search = find_turns(test::benchmark_model(), {0.1, std::nullopt, 5.0, std::nullopt});
  ASSERT_EQ(json.at("turns").size(), search.turns.size());
  for (std::size_t k = 0; k < search.turns.size(); ++k) {
    const SpeedHeldStability held =
        speed_held_stability(test::benchmark_model(), search.turns[k], DifferentiationMethod::automatic);
    const nlohmann::json& turn = json.at("turns")[k];
    EXPECT_FALSE(turn.contains("family_eigenvalue"));
    EXPECT_EQ(turn.at("T_thetaR").get<double>(), held.T_thetaR);
    for (int i = 0; i < 4; ++i) expect_complex(turn.at("eigenvalues")[i], held.eigenvalues[i]);
    EXPECT_EQ(turn.at("stable").get<bool>(), held.stable);
  }
  EXPECT_EQ(parse(whipple("turn --lean 0.1 --speed 5 --json")).at("held"), "torque");
}

TEST_F(CommandTest, StabilityMapRefusesBadInputWithOneLine) {
  for (const char* arguments :
       {"turns --stability-map --hands-free", "turns --stability-map --step 0.01",
        "turns --stability-map --lean 0:2:0.1", "turns --stability-map --lean -0.1:0.3:0.1",
        "turns --stability-map --speed 0.2:3:0.5", "turns --stability-map --speed 1:3",
        "turns --stability-map --lean 0:0.1:1", "turns --stability-map --held wind", "turns --hands-free --held speed",
        "turns --hands-free --lean 0:0.3:0.1", "turn --lean 0.1 --speed 5 --held wind"}) {
    expect_bad_input(arguments);
  }
  const CommandRun lean = whipple("turns --stability-map --lean 0:2:0.1");
  EXPECT_EQ(lean.err.rfind("whipple: turns --lean: lean: must lie in [0, pi/2)", 0), 0u) << lean.err;
}

std::vector<double> numbers_of(const std::string& line) {
  std::vector<double> row;
  std::stringstream cells(line);
  for (std::string cell; std::getline(cells, cell, ',');) {
    std::size_t used = 0;
    row.push_back(std::stod(cell, &used));
    EXPECT_EQ(used, cell.size()) << cell;
  }
  return row;
}

/// The largest of the terms a s, b and c T whose sum is a turn's (phi'', delta'')
/// (turn_equations.hpp) [rad/s^2].
double term_size(double phi, double delta, double v, double T_delta) {
  const TurnCoefficients c = TurnEquations(test::benchmark_model()).at(phi, delta);
  const double theta_R_dot = v / test::benchmark_model().geometry().rR;
  return std::max({(c.velocity * theta_R_dot * theta_R_dot).cwiseAbs().maxCoeff(), c.gravity.cwiseAbs().maxCoeff(),
                   (c.torque * T_delta).cwiseAbs().maxCoeff()});
}

/// The summary of a `turns --json --csv CSV` run and every row of CSV against the model: the
/// given quantity as given, the turn's accelerations at rounding level, the same stability.
void expect_family_rows(const CommandRun& run, const std::string& csv, const nlohmann::json& given) {
  const nlohmann::json summary = parse(run);
  EXPECT_EQ(summary.at("given"), given);
  std::stringstream lines(test::read_file(csv));
  std::string header;
  std::getline(lines, header);
  EXPECT_EQ(header,
            "family,phi [rad],delta [rad],theta_B [rad],v [m/s],T_delta [N m],radius [m],psi_dot [rad/s],"
            "re1 [1/s],im1 [1/s],re2 [1/s],im2 [1/s],re3 [1/s],im3 [1/s],re4 [1/s],im4 [1/s],family_re "
            "[1/s],stable,on_the_ground");
  std::vector<std::size_t> points(summary.at("families").size(), 0);
  for (std::string line; std::getline(lines, line);) {
    const std::vector<double> row = numbers_of(line);
    if (row.size() != 19u) {
      ADD_FAILURE() << line;
      continue;
    }
    const auto family = static_cast<std::size_t>(row[0]);
    if (family < 1 || family > points.size()) {
      ADD_FAILURE() << "family out of range: " << line;
      continue;
    }
    ++points[family - 1];
    if (given.contains("v")) {
      EXPECT_EQ(row[4], given.at("v").get<double>()) << line;
    } else {
      EXPECT_EQ(row[5], given.at("T_delta").get<double>()) << line;
    }
    // The row's own numbers, read back exactly (17 digits), are a turn of the model.
    const SteadyTurn turn = steady_turn(test::benchmark_model(), row[1], row[2], row[4], row[5]);
    // The rounding of the terms that cancel in the accelerations: 1e-12 rad/s^2 where they
    // are below 5 rad/s^2 (measured: 7e-14), else 1e-12 of their size (measured: 1.8e-13 of
    // it; near steer +-pi/2 at a fixed speed the torque reaches millions of N m and the terms
    // grow with it).
    const double limit = std::max(1e-12, 1e-12 * term_size(row[1], row[2], row[4], row[5]));
    EXPECT_LT(turn.accelerations.cwiseAbs().maxCoeff(), limit) << line;
    EXPECT_EQ(row[17], turn.stability.stable ? 1.0 : 0.0) << line;
    EXPECT_EQ(row[18], turn.on_the_ground ? 1.0 : 0.0) << line;
    EXPECT_EQ(row[3], turn.theta_B) << line;  // the same doubles in, the same pitch out
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_EQ(summary.at("families")[k].at("points").get<std::size_t>(), points[k]) << "family " << k + 1;
  }
  EXPECT_FALSE(points.empty());
}

TEST_F(CommandTest, TurnsCsvRowsAreSteadyTurnsOfTheModel) {
  const std::string csv = (dir_ / "turns.csv").string();
  expect_family_rows(whipple("turns --hands-free --step 0.04 --json --csv " + csv), csv, {{"T_delta", 0.0}});
  expect_family_rows(whipple("turns --speed 5 --step 0.04 --json --csv " + csv), csv, {{"v", 5.0}});
}

// The map's figure for either held quantity, with its grid's CSV: a row per grid point, the
// stability of each the JSON's.
TEST_F(CommandTest, StabilityMapFigureIsDrawnWithItsData) {
  for (const std::string held : {"torque", "speed"}) {
    const fs::path figures = dir_ / ("map_" + held);
    const CommandRun run = whipple("turns --stability-map --held " + held +
                                   " --speed 3:7:1 --lean 0:0.3:0.1 --json --figures " + figures.string());
    if (run.status == 2 && run.err.find("no Python") != std::string::npos) GTEST_SKIP() << run.err;
    const nlohmann::json summary = parse(run);
    const std::string stem = "turn_stability_" + held;
    EXPECT_EQ(summary.at("figures"), (nlohmann::json{stem + ".png", stem + ".svg"}));
    static const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
    EXPECT_EQ(test::read_file(figures / (stem + ".png")).substr(0, 8), kPngSignature) << held;
    std::stringstream data(test::read_file(figures / (stem + "_grid.csv")));
    std::string header;
    std::getline(data, header);
    std::size_t row = 0;
    for (std::string line; std::getline(data, line); ++row) {
      ASSERT_LT(row, summary.at("grid").size());
      const nlohmann::json& node = summary.at("grid")[row];
      EXPECT_EQ(numbers_of(line)[7] == 1.0, node.value("stable", false)) << line;
    }
    EXPECT_EQ(row, summary.at("grid").size());
  }
}

TEST_F(CommandTest, TurnsFiguresAreDrawnWithTheirData) {
  const fs::path figures = dir_ / "figures";
  const CommandRun run = whipple("turns --hands-free --step 0.04 --json --figures " + figures.string());
  if (run.status == 2 && run.err.find("no Python") != std::string::npos) GTEST_SKIP() << run.err;
  const nlohmann::json summary = parse(run);
  EXPECT_EQ(summary.at("figures"),
            (nlohmann::json{"turn_families.png", "turn_families.svg", "turn_speeds.png", "turn_speeds.svg"}));
  static const std::string kPngSignature("\x89PNG\r\n\x1a\n", 8);
  for (const char* name : {"turn_families.png", "turn_speeds.png"})
    EXPECT_EQ(test::read_file(figures / name).substr(0, 8), kPngSignature) << name;
  std::stringstream data(test::read_file(figures / "turn_families.csv"));
  std::string header;
  std::getline(data, header);
  EXPECT_EQ(header, "family,phi [rad],delta [rad],v [m/s],stable");
  std::size_t rows = 0, points = 0;
  for (std::string line; std::getline(data, line);) rows += numbers_of(line).size() == 5u ? 1 : 0;
  for (const nlohmann::json& family : summary.at("families")) points += family.at("points").get<std::size_t>();
  EXPECT_EQ(rows, points);
}

}  // namespace
}  // namespace whipple
