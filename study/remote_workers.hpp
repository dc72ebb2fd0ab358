// Workers outside this process (MPI ranks) that take tasks from a study's WorkerPool and
// return their rows, and the run of a study that uses them.
#pragma once

#include <filesystem>
#include <optional>

#include "whipple/study/study_runner.hpp"
#include "worker_pool.hpp"

namespace whipple::study {

class RemoteWorkers {
 public:
  virtual ~RemoteWorkers() = default;
  /// Serves one request of a remote worker (a finished row, a request for a task), if one
  /// is waiting, or with `wait` the next to come; returns the row it brought, if any.
  virtual std::optional<Row> poll(WorkerPool& pool, bool wait) = 0;
  /// Whether every remote worker has been told that no task is left.
  virtual bool finished() const = 0;
};

/// run_study, with `remote` taking tasks beside the local threads (nullptr: none).
StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, RemoteWorkers* remote);

}  // namespace whipple::study
