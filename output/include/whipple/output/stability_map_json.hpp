// The stability map of the steady turns (turns/stability_map.hpp) as JSON: the document of
// `whipple turns --stability-map --json` and the dict of whipple.stability_map.
#pragma once

#include <string>
#include <vector>

#include "whipple/output/json_text.hpp"
#include "whipple/turns/stability_map.hpp"

namespace whipple::output {

/// {"bicycle", "held": "torque" | "speed", "options", "grid", "boundaries", "meeting_points",
/// "largest_stable_lean", "figures"}: each grid point {v, phi, turn} and, where the branch
/// reaches it, {delta, T_delta, radius, largest_real, stable, deciding: "real" | "complex",
/// eigenvalues}; each boundary {kind: "hopf" | "real", points: [{v, phi, delta, T_delta,
/// radius, omega (hopf)}]}; each meeting point {kind, v, phi, delta, T_delta, radius};
/// largest_stable_lean {phi, v, delta, T_delta, radius} or null.
Json stability_map_json(const std::string& bicycle, const StabilityMap& map, const std::vector<std::string>& figures);

/// The name of a held quantity in the documents: "torque" or "speed".
const char* held_name(HeldQuantity held);

}  // namespace whipple::output
