#include "whipple/animation/rest_run.hpp"

namespace whipple::animation {

SimulationResult rest_run() {
  SimulationResult run;
  run.trajectory.emplace_back();  // t = 0, q = 0, u = 0
  run.summary.status = SimulationStatus::completed;
  run.summary.message = "at rest";
  run.summary.initial = run.trajectory.front();
  run.summary.final = run.trajectory.front();
  return run;
}

}  // namespace whipple::animation
