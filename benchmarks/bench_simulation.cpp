// Speed of the simulator: the paper's section 8 run (5 s) at the default tolerances, one
// evaluation of the DAE residual IDA calls and one of its Jacobian, and the spread of cost
// over 500 random starts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "nonlinear/dae_jacobian.hpp"
#include "nonlinear/dae_residual.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/nonlinear/initial_conditions.hpp"
#include "whipple/nonlinear/random_starts.hpp"
#include "whipple/nonlinear/simulation.hpp"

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

/// A leaned, steering state of the section 8 bicycle as IDA's y and y'.
struct DaeState {
  WhippleModel model{benchmark_bicycle().values};
  dae::Vector<double> y = dae::Vector<double>::Zero(), yp = dae::Vector<double>::Zero();
  DaeState() {
    const ConsistentState start = consistent_state(model, {.phi = 0.1, .delta = 0.05, .phi_dot = 0.5, .v = 4.6});
    y.segment<8>(dae::kQ) = start.q;
    y.segment<8>(dae::kU) = start.u;
    yp.segment<8>(dae::kQ) = start.u;
    partition = best_partition(dynamics_terms(model, start.q, start.u, {}).G);
  }
  SpeedPartition partition;
};

void BM_DaeResidual(benchmark::State& state) {
  DaeState s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.y);
    benchmark::DoNotOptimize(dae_residual<double>(s.model, s.y, s.yp, GeneralizedInputs<double>{}, s.partition));
  }
}
BENCHMARK(BM_DaeResidual);

void BM_DaeJacobian(benchmark::State& state) {
  DaeState s;
  Eigen::Matrix<double, dae::kSize, dae::kSize> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.y);
    central_difference_jacobian(
        [&](double, const double* y, const double* yp, double* r) {
          Eigen::Map<dae::Vector<double>> r_map(r);
          r_map = dae_residual<double>(s.model, Eigen::Map<const dae::Vector<double>>(y),
                                       Eigen::Map<const dae::Vector<double>>(yp), {}, s.partition);
        },
        dae::kSize, 0.0, 100.0, s.y.data(), s.yp.data(), J.data());
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_DaeJacobian);

/// The robustness test's 500 random starts (tests/test_simulation_robustness.cpp: same seed),
/// 3 s each at the default tolerances, run once: median and largest CPU time per run, their
/// ratio, and IDA steps per simulated second (median over the runs); refused starts are skipped.
void BM_RandomStartGrid(benchmark::State& state) {
  std::vector<double> cpu, steps_per_second;
  for (auto _ : state) {
    cpu.clear();
    steps_per_second.clear();
    for (const InitialConditions& initial : random_starts(20261215, 500)) {
      SimulationOptions options;
      options.initial = initial;
      options.duration = 3.0;
      SimulationResult result;
      try {
        result = simulate(options);
      } catch (const InitialConditionError&) {  // a start that cannot roll is refused, not run
        continue;
      }
      cpu.push_back(result.summary.cpu_seconds);
      steps_per_second.push_back(static_cast<double>(result.summary.steps) / std::max(result.summary.t_end, 1e-3));
    }
  }
  const auto median = [](std::vector<double> x) {
    std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
    return x[x.size() / 2];
  };
  const double largest = *std::max_element(cpu.begin(), cpu.end());
  state.counters["median_ms"] = 1e3 * median(cpu);
  state.counters["max_ms"] = 1e3 * largest;
  state.counters["max_over_median"] = largest / median(cpu);
  state.counters["steps_per_s"] = median(steps_per_second);
}
BENCHMARK(BM_RandomStartGrid)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
