// A study's figures, drawn by plot_figures.py as `whipple validate` draws its own
// (whipple/common/figures.hpp): for each bicycle the outcome map and the map of settling or
// fall times over the first two quantities the study varies, with the linear v_w and v_c on
// them, and the boundary curve against speed beside v_d, v_w and v_c.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "whipple/study/study_database.hpp"
#include "whipple/study/study_description.hpp"

namespace whipple::study {

/// Whether the study has figures: two varied quantities (the maps) or a boundary search.
bool has_study_figures(const StudyDescription& description);

/// Writes the figures' data (CSV) into `dir` and draws them with `python`; returns the
/// figure files written, relative to `dir`. A map needs two varied quantities (other varied
/// quantities held at their first grid value); with fewer, or no boundary, those figures
/// are left out.
/// @throws OutputError when a file cannot be written or Python fails.
std::vector<std::string> draw_study_figures(const std::filesystem::path& dir, const StudyDescription& description,
                                            const StudyDatabase& database, const std::filesystem::path& python);

}  // namespace whipple::study
