// The explorer page (`whipple explore`, docs/explore.md): one self-contained HTML file that
// runs the nonlinear model itself, in the browser, from the WebAssembly module of the
// WHIPPLE_WASM build (wasm/explorer_module.cpp). The page's own HTML and JavaScript are
// share_directory()/explorer.html (animation/explorer.html of the sources); the module
// (share_directory()/whipple_explorer.js), the animation page's template (viewer_template()
// of animation_page.hpp, whose scene shows each run) and the bicycle are inlined into it.
#pragma once

#include <filesystem>
#include <string>

#include "whipple/core/parameter_set.hpp"

namespace whipple::animation {

/// The explorer page of `bicycle`, its parameters the page's first.
/// @throws InputError (one line naming the file) when explorer.html, the module or the
///   animation page's files cannot be read or break the page.
std::string explorer_page(const ParameterSet& bicycle);

/// explorer_page written to `path` whole (never a half-written page).
/// @throws OutputError naming the path when it cannot be written; as explorer_page.
void write_explorer_page(const std::filesystem::path& path, const ParameterSet& bicycle);

}  // namespace whipple::animation
