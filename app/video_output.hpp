// --video FILE.mp4|.gif of `simulate`: the run drawn frame by frame by matplotlib's animation
// writers (FFMpegWriter, PillowWriter) from the animation page's data (whipple/animation/
// animation_data.hpp), by plot_figures.py's "video" (animation/run_video.py). docs/animation.md,
// "Videos".
#pragma once

#include <string>
#include <utility>

#include "whipple/core/parameter_set.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::app {

struct VideoOptions {
  std::string path;              ///< FILE.mp4 or FILE.gif; no video if empty
  int fps = 30;                  ///< frames per second
  std::string size{"1280x720"};  ///< WIDTHxHEIGHT [pixels]
  std::string python;            ///< the Python that draws it (figures.hpp, find_python)
};

/// The width and height of --size "WxH", each even and 16 to 7680 pixels.
/// @throws UsageError naming --size otherwise.
std::pair<int, int> video_size(const std::string& size);

/// Writes the video of `run` of `bicycle` to options.path whole, a progress bar on stderr.
/// @throws UsageError "--video: ..." (one line) for an extension other than .mp4 and .gif, an
///   MP4 without ffmpeg on PATH, a missing Python or a video that cannot be drawn or written.
void write_command_video(const VideoOptions& options, const ParameterSet& bicycle, const SimulationResult& run);

}  // namespace whipple::app
