// The outcome rules: what became of a simulated run (docs/studies.md, "Outcomes"). The run
// goes on until the fate watch (fate.hpp) decides its future, a fall or a lift-off ends it,
// or the maximum duration passes undecided. The uncontrolled bicycle is conservative, so a
// run that recovers does not return to its start: the push's energy goes into forward speed.
#pragma once

#include "whipple/simulation/simulation.hpp"
#include "whipple/study/fate.hpp"
#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// The outcome and figures of a finished run whose samples `watch` read (through
/// SimulationOptions::stop_when): every RunRecord field but run, hash, bicycle and start.
/// - failed: the simulator's status "failed"; fell / lifted: status "fell" by the lean limit /
///   by a normal force, fall_time the event's time;
/// - stopped: the watch's fate, decided_time its time; a recovered run's final speed is the
///   upright speed of its energy (FateWatch::final_speed);
/// - completed (the maximum duration reached): undecided.
RunRecord judge_run(const SimulationResult& result, const FateWatch& watch);

/// The outcome of a fate.
Outcome outcome_of(Fate fate);

}  // namespace whipple::study
