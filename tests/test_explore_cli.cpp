// `whipple explore --bicycle B --output FILE.html`: an unknown bicycle, an unwritable path and a
// share folder without the page's WebAssembly module (docs/explore.md, "Building") each exit
// with status 2 and one line naming the cause, nothing written. The share folder is the
// program's own (share/whipple beside it), seen through a folder of links (WHIPPLE_SHARE_DIR)
// whose module is a stand-in or absent, so that the tests do not need the WHIPPLE_WASM build.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"

namespace whipple {
namespace {

using test::CommandRun;
namespace fs = std::filesystem;

constexpr const char* kExplorerModule = "whipple_explorer.js";

class ExploreTest : public test::CommandTest {
 protected:
  void TearDown() override {
    ::unsetenv("WHIPPLE_SHARE_DIR");
    CommandTest::TearDown();
  }

  /// WHIPPLE_SHARE_DIR set to links to the program's share/whipple, the module left out and,
  /// with `stand_in`, replaced by a file of its name.
  fs::path use_share_folder(bool stand_in) const {
    const fs::path installed =
        (fs::path(WHIPPLE_EXECUTABLE).parent_path() / ".." / "share" / "whipple").lexically_normal();
    const fs::path share = dir_ / "share";
    fs::create_directories(share);
    for (const fs::directory_entry& entry : fs::directory_iterator(installed))
      if (entry.path().filename() != kExplorerModule)
        fs::create_symlink(fs::absolute(entry.path()), share / entry.path().filename());
    if (stand_in) std::ofstream(share / kExplorerModule) << "// a stand-in for the module\n";
    ::setenv("WHIPPLE_SHARE_DIR", share.c_str(), 1);
    return share;
  }

  /// expect_refused, and no temporary file of the atomic writer left beside `output`.
  void expect_refused_unwritten(const std::string& arguments, const std::string& named, const fs::path& output) const {
    expect_refused(arguments, named, output);
    if (fs::exists(output.parent_path())) {
      EXPECT_TRUE(fs::is_empty(output.parent_path())) << "a temporary file left beside " << output;
    }
  }
};

TEST_F(ExploreTest, StandInModuleIsWrittenIntoThePage) {
  // The positive case the refusals below are told apart from: the same folder writes the page.
  use_share_folder(true);
  const fs::path page = dir_ / "explore.html";
  const CommandRun run = whipple("explore --output " + page.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(test::read_file(page).find("a stand-in for the module"), std::string::npos);
}

TEST_F(ExploreTest, UnknownBicycleIsRefused) {
  use_share_folder(true);
  const fs::path page = dir_ / "pages" / "explore.html";
  fs::create_directories(page.parent_path());
  expect_refused_unwritten("explore --bicycle no-such-bicycle --output " + page.string(), "no-such-bicycle", page);
}

TEST_F(ExploreTest, UnwritablePathIsRefused) {
  use_share_folder(true);
  const fs::path page = dir_ / "no-such-folder" / "explore.html";
  expect_refused_unwritten("explore --output " + page.string(), page.parent_path().string(), page);
}

TEST_F(ExploreTest, MissingModuleIsRefused) {
  const fs::path share = use_share_folder(false);
  const fs::path page = dir_ / "pages" / "explore.html";
  fs::create_directories(page.parent_path());
  expect_refused_unwritten("explore --output " + page.string(), (share / kExplorerModule).string(), page);
}

}  // namespace
}  // namespace whipple
