// Workers outside this process (MPI ranks) that take tasks from a study's WorkerPool and
// return their rows, and the run of a study that uses them.
#pragma once

#include <chrono>
#include <filesystem>
#include <vector>

#include "whipple/study/study_runner.hpp"
#include "worker_pool.hpp"

namespace whipple::study {

class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  /// Serves every request of a remote worker that is waiting (its finished rows, a request
  /// for more tasks), waiting at most `wait` for one when none is; returns the rows they
  /// brought, in the order they came.
  virtual std::vector<Row> poll(WorkerPool& pool, std::chrono::milliseconds wait) = 0;
  /// Whether every remote worker has been told that no task is left.
  virtual bool finished() const = 0;
};

/// run_study with `jobs` local worker threads (0: none) and `remote` taking tasks beside them
/// (nullptr: none).
StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, int jobs, RemoteWorkers* remote);

}  // namespace whipple::study
