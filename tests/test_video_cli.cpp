// `whipple simulate --video FILE.mp4|.gif`: a 0.5 s run at 10 frames per second and 160 x 120
// pixels (small, so that the test takes a second or two) gives a GIF and an MP4 of
// floor(0.5 * 10) + 1 = 6 frames of that size (Pillow and ffprobe count them), and a run that
// falls between two frame times one more, at its event; an unknown
// extension, an unwritable path, an MP4 without ffmpeg on PATH and a bad --size are refused
// in one line with status 2, the run's CSV, page and summary still written for all but the last.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_runner.hpp"

namespace whipple {
namespace {

using test::CommandRun;
namespace fs = std::filesystem;

constexpr const char* kShortRun = "simulate --duration 0.5 --fps 10 --size 160x120";

class VideoTest : public test::PythonCommandTest {
 protected:
  /// The output of a shell command, run in the test's folder.
  std::string output_of(const std::string& command) const {
    const fs::path out = dir_ / "probe";
    EXPECT_EQ(std::system((command + " > " + out.string()).c_str()), 0) << command;
    return test::read_file(out);
  }

  void expect_refused_after_the_run(const std::string& arguments, const std::string& named,
                                    const fs::path& video) const {
    const fs::path csv = dir_ / "run.csv", page = dir_ / "run.html";
    const CommandRun run =
        whipple(arguments + " --csv " + csv.string() + " --animation " + page.string() + " --video " + video.string());
    EXPECT_EQ(run.status, 2) << run.err;
    ASSERT_FALSE(run.err.empty());
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "stderr is not one line: " << run.err;
    EXPECT_NE(run.err.find(named), std::string::npos) << run.err;
    EXPECT_NE(run.out.find("status: completed"), std::string::npos) << "the summary is printed: " << run.out;
    EXPECT_TRUE(fs::exists(csv));
    EXPECT_TRUE(fs::exists(page));
    EXPECT_FALSE(fs::exists(video));
  }
};

TEST_F(VideoTest, GifHasTheFramesAndSize) {
  const fs::path gif = dir_ / "run.gif";
  const CommandRun run = whipple(std::string(kShortRun) + " --video " + gif.string());
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_NE(run.err.find("6/6 frames"), std::string::npos) << "the progress bar: " << run.err;
  const std::string probe =
      output_of(std::string(WHIPPLE_TEST_PYTHON) + " -c \"from PIL import Image; im = Image.open('" + gif.string() +
                "'); print(im.n_frames, *im.size)\"");
  EXPECT_EQ(probe, "6 160 120\n");
}

TEST_F(VideoTest, ARunThatFallsEndsOnItsEvent) {
  // The section 8 push at 1 m/s: the front wheel lifts off at t_end = 0.8165 s, between the
  // frame times 0.8 and 0.9: frames k / 10 for k = 0 .. 8, and one more at the event.
  const fs::path gif = dir_ / "fall.gif", csv = dir_ / "fall.csv";
  const CommandRun run = whipple("simulate --speed 1 --duration 3 --fps 10 --size 160x120 --csv " + csv.string() +
                                 " --video " + gif.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string table = test::read_file(csv);
  const std::size_t last = table.rfind('\n', table.size() - 2) + 1;
  const double t_end = std::stod(table.substr(last, table.find(',', last) - last));
  ASSERT_GT(t_end * 10, 8.0);
  ASSERT_LT(t_end * 10, 9.0);
  const std::string probe =
      output_of(std::string(WHIPPLE_TEST_PYTHON) + " -c \"from PIL import Image; print(Image.open('" + gif.string() +
                "').n_frames)\"");
  EXPECT_EQ(probe, "10\n");
}

TEST_F(VideoTest, Mp4HasTheFramesAndSize) {
  const fs::path mp4 = dir_ / "run.mp4";
  const CommandRun run = whipple(std::string(kShortRun) + " --video " + mp4.string());
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string probe = output_of(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries stream=nb_read_frames,width,height "
      "-of csv=p=0 " +
      mp4.string());
  EXPECT_EQ(probe, "160,120,6\n");
}

TEST_F(VideoTest, UnknownExtensionIsRefusedAndTheRestWritten) {
  expect_refused_after_the_run(kShortRun, "FILE.mp4 or FILE.gif", dir_ / "run.avi");
}

TEST_F(VideoTest, UnwritablePathIsRefusedAndTheRestWritten) {
  const fs::path gif = dir_ / "no-such-folder" / "run.gif";
  expect_refused_after_the_run(kShortRun, gif.string(), gif);
}

TEST_F(VideoTest, Mp4WithoutFfmpegIsRefusedAndTheRestWritten) {
  // whipple run with a PATH without ffmpeg (the Python is given by WHIPPLE_PYTHON; std::system
  // runs /bin/sh by its path).
  const fs::path empty = dir_ / "empty-path";
  fs::create_directories(empty);
  const std::string path = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  ::setenv("PATH", empty.c_str(), 1);
  expect_refused_after_the_run(kShortRun, "ffmpeg", dir_ / "run.mp4");
  ::setenv("PATH", path.c_str(), 1);
}

TEST_F(VideoTest, BadSizeIsRefused) {
  expect_bad_input(std::string(kShortRun) + " --size 160x121 --video " + (dir_ / "run.gif").string());
  expect_bad_input(std::string(kShortRun) + " --size big --video " + (dir_ / "run.gif").string());
}

}  // namespace
}  // namespace whipple
