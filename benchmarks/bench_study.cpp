// Speed of studies: runs per second of 5 s runs (the studies' default integration, ERK at
// rtol 1e-8), with one worker and with two, written into a fresh database each time; the
// ratio of the two per-worker rates is the parallel efficiency.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include <unistd.h>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/study/study_runner.hpp"

namespace {

using namespace whipple;
using namespace whipple::study;

/// 100 runs over speed 1 ... 10 m/s and lean-rate push 0 ... 1.8 rad/s: recoveries, weaves,
/// turns and falls, as a study meets them.
StudyDescription study_of_100() {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle()};
  description.grid = {{StartQuantity::speed, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}},
                      {StartQuantity::lean_rate, {0, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.6, 1.8}}};
  description.duration = 5.0;
  return description;
}

/// Argument: the number of workers.
void BM_StudyRuns(benchmark::State& state) {
  const StudyDescription description = study_of_100();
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
BENCHMARK(BM_StudyRuns)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace
