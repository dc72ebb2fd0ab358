// The families of steady turns (turns/turn_families.hpp) as JSON: the document of
// `whipple turns --hands-free|--speed V --json` and the dict of whipple.turns.
#pragma once

#include <string>
#include <vector>

#include "whipple/output/json_text.hpp"
#include "whipple/turns/turn_families.hpp"

namespace whipple::output {

/// {"bicycle", "given": {"v"} at one speed | {"T_delta": 0} hands-free, "options": {"step",
/// "max_speed" (hands-free)}, "families", "figures"}: each family {family (from 1), points,
/// phi, delta, and the varying quantity (T_delta at one speed, v hands-free), each a {min,
/// max} range, stable_parts}, each stable part (a run of consecutive stable turns) {points,
/// phi, delta, the varying quantity}. Every family holds a turn at least, as
/// trace_turn_families returns them.
Json turn_families_json(const std::string& bicycle, const FamilyOptions& options,
                        const std::vector<TurnFamily>& families, const std::vector<std::string>& figures);

/// The key of what varies along a family besides the angles: "v" for hands-free turns (no
/// speed in `options`), "T_delta" for the turns at one speed.
const char* varying_key(const FamilyOptions& options);

}  // namespace whipple::output
