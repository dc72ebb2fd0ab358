// The animation page of a run: one self-contained HTML file that a browser opens from disk
// with no network. The page's own HTML and JavaScript are share_directory()/viewer.html (from
// animation/viewer.html of the sources); three.js and its OrbitControls (Debian's libjs-three,
// three_directory(), whipple/common/installation.hpp) and the run's data (animation_data.hpp)
// are inlined into it. What the page shows and its JavaScript hook: docs/animation.md.
#pragma once

#include <filesystem>
#include <string>

#include "whipple/animation/animation_data.hpp"  // PageOptions
#include "whipple/core/parameters.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::animation {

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
