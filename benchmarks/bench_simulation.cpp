// Speed of the simulator (issue 3): the paper's section 8 run (5 s) at the default
// tolerances, and one evaluation of the DAE residual IDA calls.
#include <benchmark/benchmark.h>

#include "core/builtin_bicycles.hpp"
#include "nonlinear/dae_residual.hpp"
#include "nonlinear/initial_conditions.hpp"
#include "nonlinear/simulation.hpp"

namespace {

using namespace whipple;

void BM_Section8Run(benchmark::State& state) {
  const SimulationOptions options;  // the defaults are the section 8 run
  long steps = 0;
  for (auto _ : state) {
    const SimulationResult result = simulate(options);
    steps = result.summary.steps;
    benchmark::DoNotOptimize(result.trajectory.back().v);
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Section8Run)->Unit(benchmark::kMillisecond);

void BM_DaeResidual(benchmark::State& state) {
  const WhippleModel model(benchmark_bicycle().values);
  const ConsistentState start = consistent_state(model, {.phi = 0.1, .delta = 0.05, .phi_dot = 0.5, .v = 4.6});
  dae::Vector<double> y = dae::Vector<double>::Zero(), yp = dae::Vector<double>::Zero();
  y.segment<8>(dae::kQ) = start.q;
  y.segment<8>(dae::kU) = start.u;
  yp.segment<8>(dae::kQ) = start.u;
  for (auto _ : state) {
    benchmark::DoNotOptimize(y);
    benchmark::DoNotOptimize(dae_residual<double>(model, y, yp, GeneralizedInputs<double>{}));
  }
}
BENCHMARK(BM_DaeResidual);

}  // namespace
