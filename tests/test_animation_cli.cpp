// `whipple simulate --animation FILE.html`: the page of the section 8 run is one file with
// every script inline and within its aim of 1.5 MB (docs/animation.md, "Size"); a page that
// cannot be written, or three.js missing, exits with status 2 and one line naming the path or
// the folder, and the run's CSV is still written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace whipple {
namespace {

using test::CommandRun;
using test::CommandTest;
namespace fs = std::filesystem;

void expect_one_line_naming(const CommandRun& run, const std::string& name) {
  EXPECT_EQ(run.status, 2) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  ASSERT_FALSE(run.err.empty());
  EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "stderr is not one line: " << run.err;
  EXPECT_NE(run.err.find(name), std::string::npos) << run.err;
}

TEST_F(CommandTest, AnimationPageOfSection8IsOneFileWithinItsAim) {
  const fs::path page = dir_ / "section8.html";
  const CommandRun run = whipple("simulate --animation " + page.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string html = test::read_file(page);
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "every script is inline";
  EXPECT_NE(html.find("REVISION=\"111\""), std::string::npos) << "three.js r111 inlined";
  EXPECT_NE(html.find("THREE.OrbitControls"), std::string::npos) << "OrbitControls inlined";
  EXPECT_EQ(html.find("@@"), std::string::npos) << "a place of viewer.html left unfilled";
  EXPECT_LT(fs::file_size(page), 1500000u);
}

TEST_F(CommandTest, AnimationToAnUnwritablePathExitsTwoAndWritesTheCsv) {
  const fs::path csv = dir_ / "run.csv", page = dir_ / "no-such-folder" / "page.html";
  const CommandRun run = whipple("simulate --duration 0.5 --csv " + csv.string() + " --animation " + page.string());
  expect_one_line_naming(run, page.string());
  EXPECT_NE(run.err.find("--animation"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(page));
}

TEST_F(CommandTest, AnimationWithoutThreeJsExitsTwoAndWritesTheCsv) {
  const fs::path csv = dir_ / "run.csv", page = dir_ / "page.html", empty = dir_ / "no-three";
  fs::create_directories(empty);
  ::setenv("WHIPPLE_THREE_DIR", empty.c_str(), 1);
  const CommandRun run = whipple("simulate --duration 0.5 --csv " + csv.string() + " --animation " + page.string());
  ::unsetenv("WHIPPLE_THREE_DIR");
  expect_one_line_naming(run, empty.string());
  EXPECT_NE(run.err.find("three.min.js"), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(page));
}

}  // namespace
}  // namespace whipple
