// The rows of a study computed on worker threads: tasks taken in order from one shared
// counter, rows handed to the calling thread in the order they finish.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>
#include <vector>

#include "whipple/study/study_description.hpp"
#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// One row to compute: a boundary speed or a run.
struct Task {
  bool boundary = false;
  long index = 0;
};

/// Tasks in order, kept as ranges of consecutive indices of one kind: a study's missing rows
/// take a few ranges (one for a new study, one more for each gap a killed study left), not a
/// Task each, so that 10^8 runs to do take no more memory than 10 of them.
class TaskList {
 public:
  TaskList() = default;
  explicit TaskList(const std::vector<Task>& tasks);
  /// Appends `task` (joined to the last range when it follows it).
  void push_back(const Task& task);
  std::size_t size() const { return size_; }
  /// The i-th task, i < size(); in O(log ranges).
  Task operator[](std::size_t i) const;

 private:
  struct Range {
    std::size_t before;  // tasks in the ranges before this one
    bool boundary;
    long first;
  };
  std::vector<Range> ranges_;
  std::size_t size_ = 0;
};

using Row = std::variant<BoundaryRecord, RunRecord>;

/// The row of `task` (search_boundary or simulate_run).
Row compute_row(const StudyDescription& description, const Task& task);

class WorkerPool {
 public:
  /// Starts `jobs` threads (0 is allowed: then take() alone hands out the tasks).
  WorkerPool(const StudyDescription& description, const TaskList& tasks, int jobs);
  ~WorkerPool();  // stops taking tasks, waits for the rows in flight
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// The next task no worker has taken, for a worker elsewhere (another MPI rank).
  std::optional<Task> take();

  /// The next finished row, waiting at most `wait` for one; nullopt if none came. Once the
  /// rows finished before it are handed out, rethrows a worker's exception.
  std::optional<Row> next_within(std::chrono::milliseconds wait);

  /// Whether every thread has ended (no task left for them), every row was handed out and no
  /// error waits to be raised.
  bool finished();

 private:
  void work();

  const StudyDescription& description_;
  const TaskList& tasks_;
  std::atomic<std::size_t> next_task_{0};
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Row> rows_;
  std::exception_ptr error_;
  std::size_t ended_ = 0;
  std::vector<std::thread> workers_;  // last: started after everything they use
};

}  // namespace whipple::study
