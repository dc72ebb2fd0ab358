// Speed of studies: runs per second of runs that go on until their outcome is decided (at most
// the default 60 s; the studies' default integration, ERK at rtol 1e-8), with one worker and
// with two, written into a fresh database each time; the ratio of the two per-worker rates is
// the parallel efficiency. And the writing alone: synthetic rows committed, and rows decoded
// as MPI ranks send them and committed.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "study/row_codec.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/study/study_database.hpp"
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

/// `count` synthetic run rows from index `first` on, every field set as in a study's row.
std::vector<RunRecord> synthetic_rows(long first, std::size_t count) {
  std::vector<RunRecord> rows(count);
  for (RunRecord& run : rows) {
    run.run = first++;
    run.hash = "0123456789abcdef";
    run.bicycle = "benchmark";
    run.start.v = 0.001 * static_cast<double>(run.run);
    run.start.phi_dot = 0.5;
    run.outcome = Outcome::recovered;
    run.message = "recovered: decided at t = 3.46 s";
    run.end_time = 3.46;
    run.final_speed = 4.5712345678901234;
    run.final_lean = 1.234567890123e-5;
    run.max_abs_lean = 0.123456789012345;
    run.decided_time = 3.46;
    run.energy_drift = 1.2e-9;
    run.holonomic_residual = 2.8e-16;
    run.nonholonomic_residual = 5.3e-15;
    run.steps = 123;
    run.cpu_seconds = 0.0012345;
  }
  return rows;
}

/// The writer alone: synthetic run rows committed in batches of the argument's size (the
/// runner's batches hold 1,000), without simulating anything.
void BM_StudyWriter(benchmark::State& state) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("whipple-bench-writer-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  StudyDatabase database = StudyDatabase::create(dir, study_identity(study_of_400()));
  std::vector<RunRecord> batch(static_cast<std::size_t>(state.range(0)));
  long next = 0;
  for (auto _ : state) {
    for (RunRecord& run : batch) {
      run.run = next++;
      run.hash = "0123456789abcdef";
      run.bicycle = "benchmark";
      run.start.v = 0.001 * static_cast<double>(run.run);
      run.outcome = Outcome::recovered;
      run.message = "recovered: decided at t = 3.46 s";
      run.decided_time = 3.46;
    }
    database.insert(batch, {});
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_StudyWriter)->Arg(1)->Arg(1000)->Unit(benchmark::kMicrosecond)->UseRealTime();

/// Rank 0's work for the rows of other MPI ranks: chunks of 64 rows as the ranks send them
/// (study/row_codec.hpp) decoded and committed in batches of 1,000, without MPI itself.
void BM_StudyReceivedRows(benchmark::State& state) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("whipple-bench-received-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  StudyDatabase database = StudyDatabase::create(dir, study_identity(study_of_400()));
  constexpr std::size_t kChunk = 64, kBatch = 1000;
  long next = 0;
  std::vector<std::string> chunks;
  for (auto _ : state) {
    state.PauseTiming();
    chunks.clear();
    for (std::size_t sent = 0; sent < kBatch; sent += kChunk) {
      std::string& bytes = chunks.emplace_back();
      for (const RunRecord& run : synthetic_rows(next, std::min(kChunk, kBatch - sent))) append_row(run, bytes);
      next += static_cast<long>(std::min(kChunk, kBatch - sent));
    }
    state.ResumeTiming();
    std::vector<Row> rows;
    for (const std::string& bytes : chunks) decode_rows(bytes, rows);
    std::vector<RunRecord> batch;
    for (Row& row : rows) batch.push_back(std::move(std::get<RunRecord>(row)));
    database.insert(batch, {});
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * static_cast<long>(kBatch));
}
BENCHMARK(BM_StudyReceivedRows)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
