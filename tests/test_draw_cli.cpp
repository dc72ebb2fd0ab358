// `whipple draw --bicycle B --output FILE`: the page (one self-contained file holding the
// drawing, at rest), the side view as PNG and SVG (each written, non-empty, of its format),
// for a built-in bicycle and a parameter file; an unknown extension, an unwritable path or a
// bicycle that cannot be loaded exits with status 2 and one line, nothing written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace whipple {
namespace {

using test::CommandRun;
namespace fs = std::filesystem;

using DrawTest = test::PythonCommandTest;

TEST_F(DrawTest, PageIsOneFileAtRestWithTheDrawing) {
  const fs::path page = dir_ / "benchmark.html";
  const CommandRun run = whipple("draw --output " + page.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.out.find(page.string()), std::string::npos) << run.out;
  const std::string html = test::read_file(page);
  EXPECT_EQ(html.find("<script src"), std::string::npos) << "every script is inline";
  EXPECT_EQ(html.find("@@"), std::string::npos) << "a place of viewer.html left unfilled";
  EXPECT_NE(html.find("\"drawing\":{"), std::string::npos) << "the data hold the drawing at rest";
  EXPECT_NE(html.find("\"show_ellipsoids\":true"), std::string::npos);
}

TEST_F(DrawTest, SideViewPngAndSvgAreWritten) {
  const fs::path png = dir_ / "side.png", svg = dir_ / "side.SVG";
  ASSERT_EQ(whipple("draw --bicycle benchmark --output " + png.string()).status, 0);
  ASSERT_EQ(whipple("draw --bicycle benchmark --output " + svg.string()).status, 0);
  ASSERT_TRUE(fs::exists(png));
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_GT(fs::file_size(png), 1000u);
  EXPECT_EQ(test::read_file(png).substr(1, 3), "PNG");
  EXPECT_NE(test::read_file(svg).find("<svg"), std::string::npos);
}

TEST_F(DrawTest, ParameterFileIsDrawn) {
  const CommandRun params = whipple("params --json");  // the benchmark's parameters as a file
  ASSERT_EQ(params.status, 0) << params.err;
  const fs::path file = write("mine.json", params.out), png = dir_ / "mine.png";
  const CommandRun run = whipple("draw --bicycle " + file.string() + " --output " + png.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_GT(fs::file_size(png), 1000u);
}

TEST_F(DrawTest, UnknownExtensionIsRefused) {
  const fs::path pdf = dir_ / "side.pdf";
  expect_refused("draw --output " + pdf.string(), "FILE.html, FILE.png or FILE.svg", pdf);
}

TEST_F(DrawTest, UnwritablePathIsRefused) {
  for (const char* name : {"side.png", "page.html"}) {
    const fs::path output = dir_ / "no-such-folder" / name;
    expect_refused("draw --output " + output.string(), output.string(), output);
  }
}

TEST_F(DrawTest, UnknownBicycleIsRefused) {
  const fs::path png = dir_ / "side.png";
  expect_refused("draw --bicycle no-such-bicycle --output " + png.string(), "no-such-bicycle", png);
}

}  // namespace
}  // namespace whipple
