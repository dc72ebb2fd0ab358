#include "whipple/study/study_runner.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "remote_workers.hpp"
#include "whipple/common/concat.hpp"
#include "worker_pool.hpp"

#include "whipple/common/build_info.hpp"
#include "whipple/common/version.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/study/study_runs.hpp"
#include "whipple/study/study_status.hpp"

namespace whipple::study {
namespace {

/// The study `dir` holds, checked against `description`, or a new one.
StudyDatabase open_or_create(const StudyDescription& description, const std::filesystem::path& dir,
                             const StudyRunOptions& options) {
  const std::filesystem::path file = StudyDatabase::file_in(dir);
  StudyIdentity identity = study_identity(description);
  if (!std::filesystem::exists(file)) return StudyDatabase::create(dir, std::move(identity));
  if (!options.resume) throw StudyDatabaseError(file.string() + ": holds a study already; --resume continues it");
  StudyDatabase database = StudyDatabase::open(dir);
  if (database.identity().version != identity.version)  // every row's hash covers the version
    throw StudyDatabaseError(
        concat({file.string(), ": made by whipple ", database.identity().version, ", this is ", identity.version,
                ": resume it with that version, or start it anew in another folder"}));
  if (database.identity().description_hash != identity.description_hash ||
      database.identity().description != identity.description)
    throw StudyDatabaseError(file.string() + ": holds another study (description hash " +
                             database.identity().description_hash + ", this description's " +
                             identity.description_hash + "); a changed study needs a folder of its own");
  return database;
}

/// The rows `database` lacks, boundary speeds first (the longest tasks, so that the workers
/// finish together); refuses a present row whose hash is not its task's. The rows present are
/// read one at a time and marked in a bit a row, so that memory stays small for any study.
TaskList missing_tasks(const StudyDescription& description, const std::filesystem::path& dir,
                       const StudyDatabase& database, StudyRunReport& report) {
  const std::string file = StudyDatabase::file_in(dir).string();
  std::vector<bool> boundary_done(static_cast<std::size_t>(description.boundary_count()));
  database.for_each_boundary_key([&](const RowKey& row) {
    if (row.index < 0 || row.index >= description.boundary_count() || row.hash != boundary_hash(description, row.index))
      throw StudyDatabaseError(file + ": boundary row " + std::to_string(row.index) + " does not belong to this study");
    boundary_done[static_cast<std::size_t>(row.index)] = true;
  });
  std::vector<bool> run_done(static_cast<std::size_t>(description.run_count()));
  database.for_each_run_key([&](const RowKey& row) {
    if (row.index < 0 || row.index >= description.run_count() ||
        row.hash != run_hash(description, run_start(description, row.index)))
      throw StudyDatabaseError(file + ": run " + std::to_string(row.index) + " does not belong to this study");
    run_done[static_cast<std::size_t>(row.index)] = true;
    ++report.outcomes[static_cast<std::size_t>(row.outcome)];
  });
  TaskList tasks;
  for (std::size_t b = 0; b < boundary_done.size(); ++b)
    if (!boundary_done[b]) tasks.push_back({true, static_cast<long>(b)});
  for (std::size_t r = 0; r < run_done.size(); ++r)
    if (!run_done[r]) tasks.push_back({false, static_cast<long>(r)});
  return tasks;
}

/// The next rows: one of the local workers or those the remote ones brought; empty when all
/// are done. `idle` is called whenever none is ready yet.
std::vector<Row> next_rows(WorkerPool& pool, RemoteWorkers* remote, const std::function<void()>& idle) {
  using std::chrono::milliseconds;
  for (;;) {
    if (remote == nullptr || remote->finished()) {
      if (std::optional<Row> row = pool.next_within(milliseconds(20))) return {std::move(*row)};
      idle();
      if (pool.finished()) return {};
      continue;
    }
    // The local workers go on while the remote ones are served: their rows wait in the pool.
    if (std::optional<Row> row = pool.next_within(milliseconds(0))) return {std::move(*row)};
    std::vector<Row> rows = remote->poll(pool, milliseconds(pool.finished() ? 20 : 1));
    if (!rows.empty()) return rows;
    idle();
  }
}

/// The rows received and not yet committed: committed together, every `rows` rows or
/// kBatchAge after the oldest of them, whichever comes first (a study killed at any moment
/// loses at most one batch and the rows in flight).
class Batch {
 public:
  Batch(StudyDatabase& database, std::size_t rows) : database_(database), rows_(std::max<std::size_t>(rows, 1)) {}
  void add(Row row) {
    if (runs_.empty() && boundaries_.empty()) oldest_ = std::chrono::steady_clock::now();
    if (auto* run = std::get_if<RunRecord>(&row))
      runs_.push_back(std::move(*run));
    else
      boundaries_.push_back(std::move(std::get<BoundaryRecord>(row)));
    if (runs_.size() + boundaries_.size() >= rows_) commit();
  }
  /// Commits the batch if its oldest row has waited kBatchAge.
  long committed() const { return committed_; }
  void commit_if_due() {
    if (!(runs_.empty() && boundaries_.empty()) && std::chrono::steady_clock::now() - oldest_ >= kBatchAge) commit();
  }
  void commit() {
    if (runs_.empty() && boundaries_.empty()) return;
    database_.insert(runs_, boundaries_);
    committed_ += static_cast<long>(runs_.size() + boundaries_.size());
    runs_.clear();
    boundaries_.clear();
  }

 private:
  static constexpr std::chrono::milliseconds kBatchAge{100};
  StudyDatabase& database_;
  std::size_t rows_;
  std::vector<RunRecord> runs_;
  std::vector<BoundaryRecord> boundaries_;
  std::chrono::steady_clock::time_point oldest_;
  long committed_ = 0;
};

}  // namespace

StudyIdentity study_identity(const StudyDescription& description) {
  StudyIdentity identity;
  identity.description = canonical_json(description);
  identity.version = WHIPPLE_VERSION;
  identity.description_hash = text_hash(identity.description + ' ' + identity.version);
  identity.commit = source_commit();
  identity.run_count = description.run_count();
  identity.boundary_count = description.boundary_count();
  for (const ParameterSet& bicycle : description.bicycles) {
    const CriticalSpeeds speeds = critical_speeds(linear_model(bicycle.values), bicycle.values.g);
    identity.bicycles.push_back({bicycle.name, speeds.v_d, speeds.v_w, speeds.v_c});
  }
  return identity;
}

StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return run_study(description, dir, options, options.jobs > 0 ? options.jobs : cores, nullptr);
}

StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, int jobs, RemoteWorkers* remote) {
  const auto start = std::chrono::steady_clock::now();
  std::error_code ignored;
  std::filesystem::create_directories(dir, ignored);  // for the lock; create() says what fails
  const StudyWriterLock writer(dir);
  StudyDatabase database = open_or_create(description, dir, options);
  StudyRunReport report;
  report.total = description.run_count() + description.boundary_count();
  const TaskList tasks = missing_tasks(description, dir, database, report);
  report.done_before = report.total - static_cast<long>(tasks.size());

  WorkerPool pool(description, tasks, static_cast<int>(std::min<std::size_t>(jobs, tasks.size())));
  Batch batch(database, options.batch_rows);
  for (;;) {
    std::vector<Row> rows = next_rows(pool, remote, [&batch] { batch.commit_if_due(); });
    if (rows.empty()) break;
    for (Row& row : rows) {
      if (const auto* run = std::get_if<RunRecord>(&row)) {
        ++report.outcomes[static_cast<std::size_t>(run->outcome)];
        report.cpu_seconds += run->cpu_seconds;
      } else {
        report.cpu_seconds += std::get<BoundaryRecord>(row).cpu_seconds;
      }
      batch.add(std::move(row));
      ++report.done_now;
    }
    batch.commit_if_due();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.progress)
      options.progress(
          {report.done_before + report.done_now, report.total, report.done_now, batch.committed(), report.seconds});
    if (options.interrupt && options.interrupt()) {
      report.interrupted = true;
      break;
    }
  }
  batch.commit();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace whipple::study
