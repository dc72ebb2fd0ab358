// `whipple turn ... --animation FILE.html`: the page is that of `whipple simulate` started on
// the chosen turn (its lean, steer and speed to the last digit, no lean or steer rate, its steer
// torque), byte for byte; a choice that cannot be made is refused with exit status 2 and one
// line, and no page is written.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"
#include "nonlinear_bicycles.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

using test::CommandRun;
using test::CommandTest;
using test::parse;
namespace fs = std::filesystem;

/// 17 significant digits: the text reads back as the same double.
std::string exact(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

class TurnAnimation : public CommandTest {
 protected:
  /// The page `simulate` writes from the turn `turn` (an item of `turn --json`'s "turns").
  std::string simulate_page(const nlohmann::json& turn, const std::string& duration) const {
    const fs::path page = dir_ / "simulate.html";
    const CommandRun run =
        whipple("simulate --lean " + exact(turn.at("phi")) + " --steer " + exact(turn.at("delta")) + " --speed " +
                exact(turn.at("v")) + " --lean-rate 0 --steer-rate 0 --steer-torque " + exact(turn.at("T_delta")) +
                " --duration " + duration + " --animation " + page.string());
    EXPECT_EQ(run.status, 0) << run.err;
    return test::read_file(page);
  }
};

TEST_F(TurnAnimation, ThePageIsSimulateStartedOnTheTurn) {
  const fs::path page = dir_ / "turn.html";
  const CommandRun run = whipple("turn --lean 0.2 --steer 0.05 --json --duration 1 --animation " + page.string());
  const nlohmann::json json = parse(run);
  EXPECT_EQ(run.out, whipple("turn --lean 0.2 --steer 0.05 --json").out) << "the turn's output unchanged";
  ASSERT_EQ(json.at("turns").size(), 1u);
  const std::string html = test::read_file(page);
  EXPECT_NE(html.find("id=\"whipple-run\""), std::string::npos);
  EXPECT_EQ(html, simulate_page(json.at("turns")[0], "1"));
}

TEST_F(TurnAnimation, TurnNChoosesAmongSeveral) {
  // The third of the turns at this lean and speed is the one near upright (steer 0.04 rad),
  // both wheels on the ground (the second and the fourth would lift a wheel at once).
  const TurnSearch search = find_turns(test::benchmark_model(), {0.1, std::nullopt, 5.0, std::nullopt});
  ASSERT_GE(search.turns.size(), 3u);
  ASSERT_TRUE(search.turns[2].on_the_ground);
  const fs::path page = dir_ / "turn.html";
  const nlohmann::json json =
      parse(whipple("turn --lean 0.1 --speed 5 --json --turn 3 --duration 0.5 --animation " + page.string()));
  EXPECT_EQ(test::read_file(page), simulate_page(json.at("turns")[2], "0.5"));
}

TEST_F(TurnAnimation, AChoiceThatCannotBeMadeIsRefusedWithOneLine) {
  const std::size_t count = find_turns(test::benchmark_model(), {0.1, std::nullopt, 5.0, std::nullopt}).turns.size();
  const std::string page = (dir_ / "turn.html").string();
  const std::string several = "turn --lean 0.1 --speed 5 --animation " + page;
  expect_bad_input(several);
  EXPECT_NE(whipple(several).err.find("--turn 1.." + std::to_string(count)), std::string::npos);
  for (const std::string& n : {std::string("0"), std::to_string(count + 1)}) {
    const std::string arguments = several + " --turn " + n;
    expect_bad_input(arguments);
    EXPECT_EQ(whipple(arguments).err.rfind("whipple: turn --turn: " + n + " is not one of", 0), 0u);
  }
  // A turn that would lift a wheel at once (the second at this lean and speed).
  ASSERT_FALSE(find_turns(test::benchmark_model(), {0.1, std::nullopt, 5.0, std::nullopt}).turns.at(1).on_the_ground);
  expect_bad_input(several + " --turn 2");
  EXPECT_NE(whipple(several + " --turn 2").err.find("not on the ground"), std::string::npos);
  // No turn to start from: lean and steer of opposite signs (turn_search.hpp).
  expect_bad_input("turn --lean 0.2 --steer -0.05 --animation " + page);
  // --turn and --duration belong to --animation.
  expect_bad_input("turn --lean 0.2 --steer 0.05 --turn 1");
  expect_bad_input("turn --lean 0.2 --steer 0.05 --duration 1");
  EXPECT_FALSE(fs::exists(page));
}

}  // namespace
}  // namespace whipple
