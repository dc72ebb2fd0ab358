// What the commands that draw figures (plot_figures.py, whipple/common/figures.hpp) share:
// the folder made for them and the line that names the files written.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/common/figures.hpp"

namespace whipple::app {

/// Creates `directory` and its parents when missing.
/// @throws OutputError naming `option` (e.g. "bode --figure") when it cannot be created.
void create_figure_directory(const std::filesystem::path& directory, std::string_view option);

/// draw_figures (whipple/common/figures.hpp) of `figures` in `directory` with `python`; the
/// files written, each with `directory` in front. @throws OutputError as draw_figures.
std::vector<std::string> draw_figures_into(const std::filesystem::path& directory,
                                           const std::vector<FigureSpec>& figures, const std::filesystem::path& python);

/// "figure: a.png a.svg\n" for the text output, or "" when no figure was drawn.
std::string figures_text(const std::vector<std::string>& files);

}  // namespace whipple::app
