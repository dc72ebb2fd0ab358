// --animation FILE.html of the commands that make a run (simulate, turn, study show): the
// run's page (whipple/animation/animation_page.hpp), its refusals one line naming the option.
#pragma once

#include <string>

#include "whipple/core/parameters.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::app {

/// Writes the page of `run` of `bicycle` to `path` whole.
/// @throws UsageError "--animation: ..." where three.js or the viewer cannot be read or the
///   page cannot be written (the message names the file or folder).
void write_command_animation(const std::string& path, const ParameterSet& bicycle, const SimulationResult& run);

}  // namespace whipple::app
