// `whipple turn ... --animation FILE.html`: `whipple simulate` started on one of the steady
// turns found (its lean, steer and speed, no lean or steer rate, its steer torque applied),
// its page written to FILE.html.
#pragma once

#include "simulate_command.hpp"
#include "turn_command.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple::app {

/// The page of the run from the turn of `search` that options.turn chooses, to
/// options.animation, options.duration long; the run's status (0, or
/// kSimulationFailedStatus with the failure line).
/// @throws UsageError (one line) when no turn was found, when several were and --turn is
///   not given, or N is not one of them; as simulate_command otherwise.
SimulateResult animate_turn(const TurnOptions& options, const TurnSearch& search);

}  // namespace whipple::app
