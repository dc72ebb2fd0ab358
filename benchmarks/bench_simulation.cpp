// Speed of the simulator: the paper's section 8 run (5 s) at the default tolerances by each
// integrator, one evaluation of the DAE residual IDA calls, of its Jacobian and of the ODE's
// right-hand side ERK calls, a work-precision table of both integrators, and the spread of
// cost over 500 random starts.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "simulation/dae_jacobian.hpp"
#include "simulation/dae_residual.hpp"
#include "simulation/ode_model.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/simulation/initial_conditions.hpp"
#include "whipple/simulation/random_starts.hpp"
#include "whipple/simulation/simulation.hpp"

namespace {

using namespace whipple;

/// Argument: 0 IDA, 1 ERK.
Integrator integrator_of(const benchmark::State& state) {
  return state.range(0) == 0 ? Integrator::ida : Integrator::erk;
}

/// Argument 1: the samples' content, 0 state ... 3 everything (SampleContent).
SampleContent content_of(const benchmark::State& state, int argument) {
  return static_cast<SampleContent>(state.range(argument));
}

/// The content and trajectory a caller asks for: `simulate` printing its summary alone asks
/// for energy and keeps the trajectory's ends (app/simulate_command.cpp); the others keep it.
void ask_as_its_caller(SimulationOptions& options, SampleContent content) {
  options.sample_content = content;
  options.keep_trajectory = content != SampleContent::energy;
}

/// Arguments: integrator, content. `simulate` printing its summary asks for energy (1), with
/// its files for everything (3).
void BM_Section8Run(benchmark::State& state) {
  SimulationOptions options;  // the defaults are the section 8 run
  options.integrator = integrator_of(state);
  ask_as_its_caller(options, content_of(state, 1));
  state.SetLabel(concat({to_string(options.integrator), " ", to_string(options.sample_content)}));
  long steps = 0;
  for (auto _ : state) {
    const SimulationResult result = simulate(options);
    steps = result.summary.steps;
    benchmark::DoNotOptimize(result.trajectory.back().v);
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Section8Run)->ArgsProduct({{0, 1}, {1, 3}})->Unit(benchmark::kMillisecond);

/// The section 8 run at rtol m 10^-k (atol rtol / 100; arguments: integrator, k, m, content), k = 4 ...
/// 12 with m = 1, and 2e-9, the explicit path's loosest tolerance of the 1-2-5 sequence with
/// a final state to 3e-10, each with samples of everything; the explicit path at 2e-9 and
/// 1e-10 as `simulate` printing its summary asks for it (energy), and at 1e-8, a study's
/// tolerance, as a study's run asks for it (accelerations): steps, the largest error
/// of the final coordinates and rates against the explicit run at rtol 1e-13 (which agrees
/// with IDA's at 1e-12 to 5.9e-11, test_simulation_erk), and the energy drift.
void BM_WorkPrecision(benchmark::State& state) {
  static const TrajectorySample reference = [] {
    SimulationOptions tight;
    tight.integrator = Integrator::erk;
    tight.rtol = 1e-13;
    tight.atol = 1e-15;
    return simulate(tight).summary.final;
  }();
  SimulationOptions options;
  options.integrator = integrator_of(state);
  options.rtol = static_cast<double>(state.range(2)) * std::pow(10.0, -static_cast<double>(state.range(1)));
  options.atol = 1e-2 * options.rtol;
  ask_as_its_caller(options, content_of(state, 3));
  state.SetLabel(concat({to_string(options.integrator), " ", to_string(options.sample_content)}));
  SimulationSummary summary;
  for (auto _ : state) {
    summary = simulate(options).summary;
    benchmark::DoNotOptimize(summary.final.v);
  }
  state.counters["steps"] = static_cast<double>(summary.steps);
  state.counters["error"] = std::max((summary.final.q - reference.q).cwiseAbs().maxCoeff(),
                                     (summary.final.u - reference.u).cwiseAbs().maxCoeff());
  state.counters["energy_drift"] = summary.energy.max_relative_drift;
}
BENCHMARK(BM_WorkPrecision)
    ->ArgsProduct({{0, 1}, {4, 6, 8, 9, 10, 12}, {1}, {3}})
    ->Args({0, 9, 2, 3})
    ->Args({1, 9, 2, 3})
    ->Args({1, 9, 2, 1})
    ->Args({1, 10, 1, 1})
    ->Args({1, 8, 1, 2})
    ->Unit(benchmark::kMillisecond);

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
    DaeResidual residual(s.model);  // afresh: nothing kept from the last evaluation
    benchmark::DoNotOptimize(residual(s.y, s.yp, GeneralizedInputs<double>{}, s.partition));
  }
}
BENCHMARK(BM_DaeResidual);

void BM_DaeJacobian(benchmark::State& state) {
  DaeState s;
  Eigen::Matrix<double, dae::kSize, dae::kSize> J;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.y);
    DaeResidual residual(s.model);  // afresh, as after a step; kept within the Jacobian as in a run
    central_difference_jacobian(
        [&](double, const double* y, const double* yp, double* r) {
          Eigen::Map<dae::Vector<double>> r_map(r);
          r_map = residual(Eigen::Map<const dae::Vector<double>>(y), Eigen::Map<const dae::Vector<double>>(yp), {},
                           s.partition);
        },
        dae::kSize, 0.0, 100.0, s.y.data(), s.yp.data(), J.data());
    benchmark::DoNotOptimize(J);
  }
}
BENCHMARK(BM_DaeJacobian);

/// One right-hand side of the explicit path's ODE at the same state.
void BM_OdeRightHandSide(benchmark::State& state) {
  DaeState s;
  ode::OdeModel ode(
      s.model,
      best_partition(constraint_jacobian(tree_geometry(s.model, Vector8<double>(s.y.segment<8>(dae::kQ)))),
                     PitchRate::dependent),
      s.y[dae::kQ + kThetaB],
      [](double, const Vector8<double>&, const Vector8<double>&) { return GeneralizedInputs<double>{}; });
  // Three states a rounding apart in lean, in turn: the model keeps its last two evaluations,
  // and a new x each call is what the integrator's stages are.
  std::array<ode::Vector, 3> x;
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = ode.pack(s.y.segment<8>(dae::kQ), s.y.segment<8>(dae::kU));
    x[k][3] += 1e-12 * static_cast<double>(k);  // phi, x's fourth entry (ode_model.hpp)
  }
  ode::Vector x_dot;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    ode.derivative(0.0, x[i].data(), x_dot.data());
    i = (i + 1) % x.size();
    benchmark::DoNotOptimize(x_dot);
  }
}
BENCHMARK(BM_OdeRightHandSide);

/// The robustness test's 500 random starts (tests/test_simulation_robustness.cpp: same seed),
/// 3 s each at the default tolerances, run once by each integrator: median and largest CPU time per run, their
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
      options.integrator = integrator_of(state);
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
BENCHMARK(BM_RandomStartGrid)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
