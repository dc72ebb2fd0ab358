// Speed of the propagated uncertainties (whipple/uncertainty/): the first-order critical
// speeds and eigenvalues, and Monte Carlo per parameter set, for the Fisher bicycle of
// data/bicycles.
#include <benchmark/benchmark.h>

#include <vector>

#include "whipple/common/installation.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/uncertainty/first_order.hpp"
#include "whipple/uncertainty/monte_carlo.hpp"

namespace whipple::uncertainty {
namespace {

ParameterSet fisher() { return load_bicycle((data_directory() / "bicycles" / "FisherBenchmark.txt").string()); }

// The three critical speeds with their derivatives by all 26 parameters.
void BM_FirstOrderCriticalSpeeds(benchmark::State& state) {
  const ParameterSet set = fisher();
  for (auto _ : state) benchmark::DoNotOptimize(critical_speed_uncertainty(set));
}
BENCHMARK(BM_FirstOrderCriticalSpeeds);

// The four eigenvalues with their derivatives at 101 speeds, 0 to 10 m/s.
void BM_FirstOrderEigenvalues101(benchmark::State& state) {
  const ParameterSet set = fisher();
  std::vector<double> speeds;
  for (int i = 0; i <= 100; ++i) speeds.push_back(0.1 * i);
  for (auto _ : state) benchmark::DoNotOptimize(eigen_uncertainty(set, speeds));
}
BENCHMARK(BM_FirstOrderEigenvalues101);

// Monte Carlo, critical speeds only, one thread: the time per drawn set.
void BM_MonteCarloPerSet(benchmark::State& state) {
  const ParameterSet set = fisher();
  MonteCarloOptions options;
  options.samples = 1000;
  options.validation.accept_measured_inertia = true;  // every set analysed (Fisher's H is marginal)
  for (auto _ : state) benchmark::DoNotOptimize(monte_carlo(set, options));
  state.SetItemsProcessed(state.iterations() * options.samples);
}
BENCHMARK(BM_MonteCarloPerSet)->Unit(benchmark::kMillisecond)->UseRealTime();  // the work is on a worker thread

}  // namespace
}  // namespace whipple::uncertainty
