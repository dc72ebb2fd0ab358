// The native build's choice of integrator (simulation_run.hpp): IDA, or DOP853 with IDA
// repeating a run DOP853 could not finish.
#include <string>

#include "simulation_run.hpp"

namespace whipple::detail {

void run_integrators(const RunSetup& run, SimulationResult& result) {
  const SimulationOptions& options = run.options;
  SimulationSummary& summary = result.summary;
  if (options.integrator == Integrator::erk) {
    run_erk(run, result);
    // Never a hole where IDA can go on; a run that used up its step budget stays failed.
    if (summary.status == SimulationStatus::failed && !summary.interrupted && summary.steps < options.max_steps) {
      const std::string why = summary.message;
      result = SimulationResult{};
      summary.integrator = Integrator::ida;
      summary.note = "the explicit integrator failed (" + why + "); the run was repeated by IDA";
    }
  }
  if (summary.integrator == Integrator::ida) run_ida(run, result);
}

}  // namespace whipple::detail
