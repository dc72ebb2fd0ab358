#include "worker_pool.hpp"

#include <algorithm>

#include "whipple/study/study_runs.hpp"

namespace whipple::study {

Row compute_row(const StudyDescription& description, const Task& task) {
  return task.boundary ? Row(search_boundary(description, task.index)) : Row(simulate_run(description, task.index));
}

TaskList::TaskList(const std::vector<Task>& tasks) {
  for (const Task& task : tasks) push_back(task);
}

void TaskList::push_back(const Task& task) {
  const bool follows = !ranges_.empty() && ranges_.back().boundary == task.boundary &&
                       ranges_.back().first + static_cast<long>(size_ - ranges_.back().before) == task.index;
  if (!follows) ranges_.push_back({size_, task.boundary, task.index});
  ++size_;
}

Task TaskList::operator[](std::size_t i) const {
  const auto after = std::upper_bound(ranges_.begin(), ranges_.end(), i,
                                      [](std::size_t j, const Range& range) { return j < range.before; });
  const Range& range = *(after - 1);  // ranges_[0].before is 0 <= i
  return {range.boundary, range.first + static_cast<long>(i - range.before)};
}

WorkerPool::WorkerPool(const StudyDescription& description, const TaskList& tasks, int jobs)
    : description_(description), tasks_(tasks) {
  try {
    for (int j = 0; j < jobs; ++j) workers_.emplace_back([this] { work(); });
  } catch (...) {  // a thread the system would not start: end those that did
    stop_ = true;
    for (std::thread& worker : workers_) worker.join();
    throw;
  }
}

WorkerPool::~WorkerPool() {
  stop_ = true;
  for (std::thread& worker : workers_) worker.join();
}

std::optional<Task> WorkerPool::take() {
  if (stop_) return std::nullopt;
  const std::size_t i = next_task_++;
  if (i >= tasks_.size()) return std::nullopt;
  return tasks_[i];
}

std::optional<Row> WorkerPool::next_within(std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, wait, [this] { return !rows_.empty() || error_ || ended_ == workers_.size(); });
  if (rows_.empty()) {  // the rows finished before an error are handed out first
    if (error_) std::rethrow_exception(error_);
    return std::nullopt;
  }
  Row row = std::move(rows_.front());
  rows_.pop_front();
  return row;
}

bool WorkerPool::finished() {
  std::lock_guard lock(mutex_);
  return ended_ == workers_.size() && rows_.empty() && !error_;  // an error is for next_within to raise
}

void WorkerPool::work() {
  try {
    while (const std::optional<Task> task = take()) {
      Row row = compute_row(description_, *task);
      std::lock_guard lock(mutex_);
      rows_.push_back(std::move(row));
      ready_.notify_one();
    }
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    stop_ = true;
  }
  std::lock_guard lock(mutex_);
  ++ended_;
  ready_.notify_one();
}

}  // namespace whipple::study
