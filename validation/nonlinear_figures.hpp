// Figure 4 of the paper redrawn from whipple's nonlinear simulation, and two figures beyond
// the paper: the lean of the section 8 run beside the linear prediction, and its energy error.
#pragma once

#include <filesystem>
#include <vector>

#include "whipple/common/figures.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::validation {

/// Writes figure4.csv (t, phi_dot, delta_dot, v), lean.csv (t, phi nonlinear, phi linear) and
/// energy.csv (t, (E - E0) / |E0|) for the section 8 run of the benchmark bicycle at
/// forward speed v0; returns the three figures. @throws OutputError.
std::vector<FigureSpec> section8_figures(const std::filesystem::path& directory, const SimulationResult& run,
                                         double v0);

}  // namespace whipple::validation
