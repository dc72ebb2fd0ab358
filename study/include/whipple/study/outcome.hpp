// The outcome rules: what became of a simulated run (docs/studies.md, "Outcomes"). The
// uncontrolled bicycle is conservative, so a run that recovers does not return to its start:
// the push's energy goes into forward speed. The rules therefore judge lean, steer and their
// rates only, and record the final speed.
#pragma once

#include "whipple/nonlinear/simulation.hpp"
#include "whipple/study/study_description.hpp"
#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// The outcome and figures of a finished run, by `rules`: every RunRecord field but run,
/// hash, bicycle and start.
/// - failed: the simulator's status "failed"; fell / lifted: status "fell" by the lean limit /
///   by a normal force, fall_time the event's time.
/// - upright: from settling_time to the end, at least rules.hold long, every sample has
///   |phi| < lean, |delta| < steer, |phi_dot| < lean_rate and |delta_dot| < steer_rate.
/// - turning: not upright, but the two rates stay below theirs for at least rules.hold
///   before the end (settling_time from when they do): a steady turn.
/// - weaving: any other completed run: an oscillation still present at the end.
RunRecord judge_run(const SimulationResult& result, const OutcomeRules& rules);

}  // namespace whipple::study
