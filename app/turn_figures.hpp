// The figures of `whipple turns`, drawn by plot_figures.py (whipple/common/figures.hpp): the
// families in the lean-steer plane ("turn_plane") and the speed (hands-free) or the steer
// torque (at one speed) against the lean ("turn_curve"), stable parts bold.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "whipple/turns/turn_families.hpp"

namespace whipple::app {

/// Writes turn_families.csv (family, phi, delta, v or T_delta, stable) in `dir` and draws
/// both figures from it; `speed` is that of the families, none for hands-free ones; returns the figure files written,
/// relative to `dir`.
/// @throws OutputError as write_csv and draw_figures.
std::vector<std::string> draw_turn_figures(const std::filesystem::path& dir, const std::vector<TurnFamily>& families,
                                           const std::optional<double>& speed, const std::string& bicycle,
                                           const std::filesystem::path& python);

}  // namespace whipple::app
