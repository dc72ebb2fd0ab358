#include "whipple/study/outcome.hpp"

#include <algorithm>
#include <cmath>

#include "whipple/common/number_text.hpp"

namespace whipple::study {

Outcome outcome_of(Fate fate) {
  switch (fate) {
    case Fate::recovered:
      return Outcome::recovered;
    case Fate::capsizes:
      return Outcome::capsizes;
    case Fate::weave_grows:
      return Outcome::weave_grows;
    case Fate::bounded_weave:
      return Outcome::bounded_weave;
    case Fate::steady_turn:
      return Outcome::steady_turn;
  }
  return Outcome::undecided;  // unreachable for a value of the enumeration
}

RunRecord judge_run(const SimulationResult& result, const FateWatch& watch) {
  const SimulationSummary& summary = result.summary;
  RunRecord record;
  record.message = summary.message;
  record.end_time = summary.t_end;
  record.final_speed = summary.final.v;
  record.final_lean = summary.final.q[kPhi];
  record.final_steer = summary.final.q[kDelta];
  for (const TrajectorySample& s : result.trajectory)
    record.max_abs_lean = std::max(record.max_abs_lean, std::abs(s.q[kPhi]));
  record.energy_drift = summary.energy.max_relative_drift;
  record.holonomic_residual = summary.max_holonomic_residual;
  record.nonholonomic_residual = summary.max_nonholonomic_residual;
  record.steps = summary.steps;
  record.cpu_seconds = summary.cpu_seconds;
  switch (summary.status) {
    case SimulationStatus::failed:
      record.outcome = Outcome::failed;
      break;
    case SimulationStatus::fell:
      record.outcome = summary.fall_event == FallEvent::lean_limit ? Outcome::fell : Outcome::lifted;
      record.fall_time = summary.t_end;
      break;
    case SimulationStatus::stopped:
      record.outcome = outcome_of(*watch.fate());
      record.decided_time = watch.decided_at();
      record.final_speed = watch.final_speed();
      record.message =
          std::string(to_string(record.outcome)) + ": decided at t = " + format_exact(watch.decided_at()) + " s";
      break;
    case SimulationStatus::completed:
      record.outcome = Outcome::undecided;
      break;
  }
  return record;
}

}  // namespace whipple::study
