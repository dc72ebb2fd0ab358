// The animation page of a run: one self-contained HTML file that a browser opens from disk
// with no network. The page's own HTML and JavaScript are share_directory()/viewer.html (from
// animation/viewer.html of the sources); three.js and its OrbitControls (Debian's libjs-three,
// three_directory(), whipple/common/installation.hpp) and the run's data (animation_data.hpp)
// are inlined into it. What the page shows and its JavaScript hook: docs/animation.md.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "whipple/animation/animation_data.hpp"  // PageOptions
#include "whipple/core/parameters.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::animation {

/// Where viewer.html takes the run's data (animation_data.hpp, '<' spelled \u003c), after its
/// scripts.
inline constexpr std::string_view kRunDataPlace = "@@RUN_DATA@@";

/// viewer.html with three.js and OrbitControls inlined and kRunDataPlace left in it: the page
/// of any run, whose data the explorer page (explorer_page.hpp) puts in place in the browser.
/// @throws InputError as animation_page for the files and the places.
std::string viewer_template();

/// The page of `run` of the bicycle `parameters` named `bicycle`.
/// @throws InputError (one line naming the file or folder) when viewer.html, three.min.js or
///   OrbitControls.js cannot be read or break the page (a script holding "</script", a
///   template without its places for them); as animation_data otherwise.
std::string animation_page(const std::string& bicycle, const BicycleParameters& parameters, const SimulationResult& run,
                           const PageOptions& options = {});

/// animation_page written to `path` whole (through a temporary file and a rename: never a
/// half-written page).
/// @throws OutputError naming the path when it cannot be written; as animation_page.
void write_animation_page(const std::filesystem::path& path, const std::string& bicycle,
                          const BicycleParameters& parameters, const SimulationResult& run,
                          const PageOptions& options = {});

}  // namespace whipple::animation
