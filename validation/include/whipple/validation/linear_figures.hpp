// Figure 3 of the paper redrawn from whipple's eigen-analysis: the eigenvalues against the
// forward speed, 0 <= v <= 10 m/s, with v_d, v_w, v_c and the self-stable range; and the
// tables behind it, which `whipple eigen --figure` draws with uncertainty bands.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "whipple/common/figures.hpp"
#include "whipple/core/parameters.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple::validation {

/// The table of an "eigenvalues" figure: v, Re and Im of the four tracked roots, their modes.
CsvTable eigenvalue_table(const std::vector<EigenAnalysis>& sweep);

/// Its marks: one row v_d, v_w, v_c (NaN where absent).
CsvTable critical_speed_table(const CriticalSpeeds& speeds);

/// Writes stem.csv (v, Re and Im of the four tracked roots, their modes) and
/// stem_speeds.csv (v_d, v_w, v_c; NaN where absent) to `directory`; returns the figure.
/// @throws OutputError.
FigureSpec eigenvalue_figure(const std::filesystem::path& directory, const std::string& stem, const std::string& title,
                             const BicycleParameters& bicycle);

}  // namespace whipple::validation
