// Speed of the linear model's eigen-analysis (whipple/linear/eigen_analysis.hpp) and critical
// speeds (whipple/linear/critical_speeds.hpp) for the benchmark bicycle. The aim: one speed's
// eigen-analysis within 2 microseconds.
#include <benchmark/benchmark.h>

#include <vector>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple {
namespace {

const BicycleParameters kBenchmark = benchmark_bicycle().values;

// Eigenvalues, eigenvectors and modes at one speed (4.6 m/s: the self-stable range).
void BM_EigenAnalysisOneSpeed(benchmark::State& state) {
  const LinearModel model = linear_model(kBenchmark);
  for (auto _ : state) benchmark::DoNotOptimize(eigen_analysis(model, 4.6, kBenchmark.g));
}
BENCHMARK(BM_EigenAnalysisOneSpeed);

// The matrices of (5.3) from Appendix A and the eigen-analysis at one speed.
void BM_MatricesAndEigenAnalysis(benchmark::State& state) {
  for (auto _ : state) {
    const LinearModel model = linear_model(kBenchmark);
    benchmark::DoNotOptimize(eigen_analysis(model, 4.6, kBenchmark.g));
  }
}
BENCHMARK(BM_MatricesAndEigenAnalysis);

// A tracked sweep of 10,001 speeds, 0 to 10 m/s in steps of 1 mm/s.
void BM_EigenSweep10001(benchmark::State& state) {
  const LinearModel model = linear_model(kBenchmark);
  std::vector<double> speeds(10001);
  for (std::size_t i = 0; i < speeds.size(); ++i) speeds[i] = 1e-3 * static_cast<double>(i);
  for (auto _ : state) benchmark::DoNotOptimize(eigen_sweep(model, speeds, kBenchmark.g));
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(speeds.size()));
}
BENCHMARK(BM_EigenSweep10001)->Unit(benchmark::kMillisecond);

// v_d, v_w and v_c with the default search (0 to 100 m/s, bracketed on a 0.01 m/s grid).
void BM_CriticalSpeeds(benchmark::State& state) {
  const LinearModel model = linear_model(kBenchmark);
  for (auto _ : state) benchmark::DoNotOptimize(critical_speeds(model, kBenchmark.g));
}
BENCHMARK(BM_CriticalSpeeds)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace whipple
