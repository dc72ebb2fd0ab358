// The WebAssembly build's integrator (simulation_run.hpp): DOP853 alone, as it has no SUNDIALS.
// A run DOP853 cannot finish stays failed, where the native build repeats it by IDA
// (both_integrators.cpp; docs/explore.md).
#include "simulation_run.hpp"
#include "whipple/common/check.hpp"

namespace whipple::detail {

void run_integrators(const RunSetup& run, SimulationResult& result) {
  WHIPPLE_THROW_UNLESS(run.options.integrator == Integrator::erk,
                       "simulation options: integrator: this build has the explicit integrator (erk) only, not ida");
  run_erk(run, result);
}

}  // namespace whipple::detail
