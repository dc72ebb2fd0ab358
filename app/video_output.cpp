#include "video_output.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string_view>

#include "scratch_directory.hpp"
#include "usage_error.hpp"
#include "whipple/animation/animation_data.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple::app {

std::pair<int, int> video_size(const std::string& size) {
  const std::size_t x = size.find('x');
  const auto side = [&](std::string_view text) {
    const std::optional<double> value = x == std::string::npos ? std::nullopt : whipple::parse_number(text);
    // Even sides: the MP4's H.264 frames are 4:2:0 (FFMpegWriter's yuv420p), halved both ways.
    if (!value || !(*value >= 16 && *value <= 7680) || std::fmod(*value, 2.0) != 0.0)
      throw UsageError(
          concat({"--size: ", size, ": expected WIDTHxHEIGHT, each an even whole number of pixels from 16 to 7680"}));
    return static_cast<int>(*value);
  };
  const std::string_view text(size);
  return {side(text.substr(0, x)), side(x == std::string::npos ? text : text.substr(x + 1))};
}

void write_command_video(const VideoOptions& options, const ParameterSet& bicycle, const SimulationResult& run) {
  std::string extension = std::filesystem::path(options.path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".mp4" && extension != ".gif")
    throw UsageError(concat({"--video: ", options.path, ": a video is FILE.mp4 or FILE.gif"}));
  if (extension == ".mp4" && programs_on_path("ffmpeg").empty())
    throw UsageError(concat({"--video: ", options.path,
                             ": no ffmpeg on PATH to write MP4 (Debian: ffmpeg); "
                             "a GIF needs none"}));
  const auto [width, height] = video_size(options.size);
  try {
    check_output_folder(options.path);
    const ScratchDirectory scratch;
    write_file_atomically(scratch.path() / "run.json", animation::animation_data(bicycle.name, bicycle.values, run));
    FigureSpec video;
    video.kind = "video";
    video.stem = "video";
    video.title = bicycle.name;
    video.csv = {"run.json"};
    video.extensions = {extension};
    video.fps = options.fps;
    video.width = width;
    video.height = height;
    draw_figures(scratch.path(), {video}, find_python(options.python));
    copy_file_atomically(scratch.path() / concat({"video", extension}), options.path);
  } catch (const InputError& error) {
    throw UsageError(concat({"--video: ", error.what()}));
  }
}

}  // namespace whipple::app
