// The sections on the nonlinear simulation (whipple/simulation/simulation.hpp): the section 8 energy
// run, its small-amplitude twin, the upright normal forces and the mirrored run.
#pragma once

#include <vector>

#include "whipple/simulation/simulation.hpp"
#include "whipple/validation/paper_values.hpp"
#include "whipple/validation/report.hpp"

namespace whipple::validation {

/// The runs the sections and figures use, all of the benchmark bicycle.
struct NonlinearRuns {
  SimulationResult section8;  ///< section 8 as printed: phi_dot(0) = 0.5 rad/s, v = 4.6 m/s, 5 s
  SimulationResult small;     ///< phi_dot(0) ten times smaller, run long enough to read the period
  SimulationResult mirrored;  ///< section 8 mirrored: phi_dot(0) = -0.5 rad/s
  SimulationResult upright;   ///< upright straight running at 4.6 m/s, no perturbation
};

/// Runs them at the simulator's default tolerances.
/// @throws as simulate does (for the paper's own initial conditions it does not).
NonlinearRuns run_nonlinear(const PaperSection8& paper);

/// The section 8 run, the upright normal forces, the mirrored run.
std::vector<Section> nonlinear_sections(const PaperSection8& paper, const NonlinearRuns& runs);

}  // namespace whipple::validation
