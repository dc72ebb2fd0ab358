// Speed of studies: runs per second of runs that go on until their outcome is decided (at most
// the default 60 s; the studies' default integration, ERK at rtol 1e-8), with one worker and
// with two, written into a fresh database each time; the ratio of the two per-worker rates is
// the parallel efficiency.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/study/study_runner.hpp"

namespace {

using namespace whipple;
using namespace whipple::study;

/// 400 runs over speed 0.5 ... 10 m/s and lean-rate push 0 ... 1.9 rad/s: recoveries,
/// capsizes, bounded weaves and falls, as a study meets them.
StudyDescription study_of_400() {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle()};
  GridAxis speed{StartQuantity::speed, {}}, push{StartQuantity::lean_rate, {}};
  for (int k = 1; k <= 20; ++k) speed.values.push_back(0.5 * k);
  for (int k = 0; k < 20; ++k) push.values.push_back(0.1 * k);
  description.grid = {speed, push};
  return description;
}

/// Argument: the number of workers.
void BM_StudyRuns(benchmark::State& state) {
  const StudyDescription description = study_of_400();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("whipple-bench-study-" + std::to_string(::getpid()));
  StudyRunOptions options;
  options.jobs = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    benchmark::DoNotOptimize(run_study(description, dir, options).done_now);
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * description.run_count());
  state.counters["runs_per_s_per_worker"] = benchmark::Counter(
      static_cast<double>(state.iterations() * description.run_count()) / static_cast<double>(state.range(0)),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StudyRuns)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(4.0);

}  // namespace
