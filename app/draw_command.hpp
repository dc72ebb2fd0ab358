// `whipple draw`: the bicycle at rest, upright and straight ahead, drawn so that a wrong
// parameter shows at a glance: as the animation page's 3D scene (FILE.html: mass centres,
// inertia ellipsoids, steer axis, trail and wheelbase labelled) or as a side view drawn by
// matplotlib (FILE.png, FILE.svg) from the same data (docs/animation.md, "The bicycle at rest").
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct DrawOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  std::string output;                    ///< FILE.html, FILE.png or FILE.svg
  std::string python;                    ///< the Python that draws a PNG or SVG (figures.hpp, find_python)
};

/// Writes the drawing; returns the line naming the file written.
/// @throws ParameterError for a bicycle that cannot be loaded; UsageError naming --output for
///   another extension, a path that cannot be written or a missing three.js (HTML);
///   OutputError when no Python draws the figure or it fails.
std::string draw_command(const DrawOptions& options);

void add_draw_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
