// Speed of the numerical linearization of the nonlinear model (whipple/nonlinear/linearization.hpp)
// for the benchmark bicycle. The aims: one linearization (A and B) at one speed within
// 100 microseconds by automatic differentiation and within 1 ms by finite differences.
#include <benchmark/benchmark.h>

#include <vector>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/nonlinear/linearization.hpp"
#include "whipple/nonlinear/linearization_fit.hpp"

namespace whipple {
namespace {

const BicycleParameters kBenchmark = benchmark_bicycle().values;

// A and B at 4.6 m/s (the self-stable range): the six lateral variables.
void BM_Linearize(benchmark::State& state, DifferentiationMethod method) {
  const WhippleModel model(kBenchmark);
  const OperatingPoint point = upright_straight_running(model, 4.6);
  for (auto _ : state) benchmark::DoNotOptimize(linearize(model, point, method));
}
BENCHMARK_CAPTURE(BM_Linearize, automatic, DifferentiationMethod::automatic)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Linearize, finite_differences, DifferentiationMethod::finite_differences)
    ->Unit(benchmark::kMicrosecond);

// The Jacobian with respect to all twelve variables (A, B and the coupling) at 4.6 m/s.
void BM_AccelerationJacobian(benchmark::State& state, DifferentiationMethod method) {
  const WhippleModel model(kBenchmark);
  const OperatingPoint point = upright_straight_running(model, 4.6);
  for (auto _ : state) benchmark::DoNotOptimize(acceleration_jacobian(model, point, method));
}
BENCHMARK_CAPTURE(BM_AccelerationJacobian, automatic, DifferentiationMethod::automatic)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AccelerationJacobian, finite_differences, DifferentiationMethod::finite_differences)
    ->Unit(benchmark::kMicrosecond);

// What `whipple linearize` does per method: 11 speeds at two g, and the fit of (5.3).
void BM_NumericalLinearization(benchmark::State& state, DifferentiationMethod method) {
  std::vector<double> speeds;
  for (int i = 0; i <= 10; ++i) speeds.push_back(i);
  for (auto _ : state) benchmark::DoNotOptimize(numerical_linearization(kBenchmark, speeds, method));
}
BENCHMARK_CAPTURE(BM_NumericalLinearization, automatic, DifferentiationMethod::automatic)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_NumericalLinearization, finite_differences, DifferentiationMethod::finite_differences)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace whipple
