// `whipple eigen --bicycle B1,B2,... --speeds ... --figure DIR`: Figure 3 of several bicycles
// in one figure, one colour per bicycle, each with its v_w and v_c (plot_figures.py,
// "eigenvalues_compare").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "whipple/core/parameter_set.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple::app {

/// Writes eigenvalues_compare_K.csv and eigenvalues_compare_K_speeds.csv for each bicycle K
/// (1, 2, ...: its eigenvalue table and critical speeds, as Figure 3's) in `directory` and
/// draws eigenvalues_compare.png and .svg; returns the figure files, with the directory.
/// @throws OutputError as write_csv and draw_figures.
std::vector<std::string> draw_eigen_comparison(const std::filesystem::path& directory,
                                               const std::vector<ParameterSet>& bicycles,
                                               const std::vector<std::vector<EigenAnalysis>>& sweeps,
                                               const std::filesystem::path& python);

}  // namespace whipple::app
