#include "whipple/study/outcome.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace whipple::study {
namespace {

bool rates_steady(const TrajectorySample& s, const OutcomeRules& rules) {
  return std::abs(s.u[kPhi]) < rules.lean_rate && std::abs(s.u[kDelta]) < rules.steer_rate;
}

bool upright(const TrajectorySample& s, const OutcomeRules& rules) {
  return std::abs(s.q[kPhi]) < rules.lean && std::abs(s.q[kDelta]) < rules.steer && rates_steady(s, rules);
}

/// The time from which every sample to the end keeps `holds`, if that lasts rules.hold.
template <class Holds>
std::optional<double> settled_since(const Trajectory& samples, const OutcomeRules& rules, Holds holds) {
  auto first_held = samples.end();
  while (first_held != samples.begin() && holds(*(first_held - 1), rules)) --first_held;
  if (first_held == samples.end()) return std::nullopt;
  const double since = first_held->t;
  if (samples.back().t - since < rules.hold) return std::nullopt;
  return since;
}

Outcome fall_outcome(FallEvent event) {
  return event == FallEvent::lean_limit ? Outcome::fell : Outcome::lifted;
}

}  // namespace

RunRecord judge_run(const SimulationResult& result, const OutcomeRules& rules) {
  const SimulationSummary& summary = result.summary;
  const Trajectory& samples = result.trajectory;
  RunRecord record;
  record.message = summary.message;
  record.end_time = summary.t_end;
  record.final_speed = summary.final.v;
  record.final_lean = summary.final.q[kPhi];
  record.final_steer = summary.final.q[kDelta];
  for (const TrajectorySample& s : samples) record.max_abs_lean = std::max(record.max_abs_lean, std::abs(s.q[kPhi]));
  record.energy_drift = summary.energy.max_relative_drift;
  record.holonomic_residual = summary.max_holonomic_residual;
  record.nonholonomic_residual = summary.max_nonholonomic_residual;
  record.steps = summary.steps;
  record.cpu_seconds = summary.cpu_seconds;
  switch (summary.status) {
    case SimulationStatus::failed:
      record.outcome = Outcome::failed;
      return record;
    case SimulationStatus::fell:
      record.outcome = fall_outcome(summary.fall_event);
      record.fall_time = summary.t_end;
      return record;
    case SimulationStatus::completed:
      break;
  }
  if ((record.settling_time = settled_since(samples, rules, upright))) {
    record.outcome = Outcome::upright;
  } else if ((record.settling_time = settled_since(samples, rules, rates_steady))) {
    record.outcome = Outcome::turning;
  } else {
    record.outcome = Outcome::weaving;
  }
  return record;
}

}  // namespace whipple::study
