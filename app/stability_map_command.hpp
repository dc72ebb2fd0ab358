// `whipple turns --stability-map`: where the steady turns continuing upright straight running
// are stable over speed and lean (turns/stability_map.hpp), as text or JSON, the grid as CSV,
// and the figure of the (speed, lean) plane.
#pragma once

#include <string>

#include "turns_command.hpp"

namespace whipple::app {

/// The map's summary; writes the CSV and the figure when asked.
/// @throws UsageError "turns --OPTION: ..." for an option of the families (--hands-free,
///   --step, --max-speed) or a range the map refuses (StabilityMapOptions::validate);
///   ParameterError, NonlinearModelError and OutputError as turns_command.
std::string stability_map_command(const TurnsOptions& options);

}  // namespace whipple::app
