#include "whipple/study/study_mpi.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "remote_workers.hpp"
#include "row_codec.hpp"
#include "whipple/study/study_description.hpp"

#ifdef WHIPPLE_HAVE_MPI
#include <mpi.h>
#endif

namespace whipple::study {
namespace {

/// The number of ranks an MPI launcher (Open MPI's mpirun, a PMI launcher such as srun)
/// started, from the environment it sets; 0 without a launcher.
int launched_ranks() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(variable); value != nullptr) return std::atoi(value);
  return 0;
}

}  // namespace

#ifdef WHIPPLE_HAVE_MPI

namespace {

// kRequest: the rows of the last chunk (row_codec.hpp; none on the first request), which asks
// for the next.
enum Tag : int { kRequest = 1, kTask = 2, kError = 3 };

void send_bytes(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_BYTE, to, tag, MPI_COMM_WORLD);
}

/// The message `status` announces, received.
std::string receive_bytes(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_BYTE, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

/// A chunk as {boundary, index} pairs; no pair: no task left.
void send_tasks(const std::vector<Task>& tasks, int to) {
  std::vector<long> message;
  for (const Task& task : tasks) message.insert(message.end(), {task.boundary ? 1L : 0L, task.index});
  MPI_Send(message.data(), static_cast<int>(message.size()), MPI_LONG, to, kTask, MPI_COMM_WORLD);
}

std::vector<Task> receive_tasks() {
  MPI_Status status;
  MPI_Probe(0, kTask, MPI_COMM_WORLD, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_LONG, &count);
  std::vector<long> message(static_cast<std::size_t>(count));
  MPI_Recv(message.data(), count, MPI_LONG, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::vector<Task> tasks;
  for (std::size_t i = 0; i + 1 < message.size(); i += 2) tasks.push_back({message[i] == 1, message[i + 1]});
  return tasks;
}

/// The next chunk of `pool`'s tasks: up to `runs` runs, or one boundary speed alone (the
/// boundary speeds come first, each a search of dozens of runs); empty when none is left.
std::vector<Task> take_chunk(WorkerPool& pool, long runs) {
  std::vector<Task> chunk;
  while (static_cast<long>(chunk.size()) < runs) {
    const std::optional<Task> task = pool.take();
    if (!task) break;
    chunk.push_back(*task);
    if (task->boundary) break;
  }
  return chunk;
}

/// The other ranks, seen from rank 0.
class MpiWorkers : public RemoteWorkers {
 public:
  MpiWorkers(int size, long chunk_runs) : active_(size - 1), chunk_runs_(std::max(1L, chunk_runs)) {}

  std::vector<Row> poll(WorkerPool& pool, std::chrono::milliseconds wait) override {
    // Probed, not received blocking: the wait is short and sleeps, leaving the core to rank
    // 0's worker threads (and to the other ranks where they share cores).
    constexpr std::chrono::microseconds kProbeInterval{50};
    const auto until = std::chrono::steady_clock::now() + wait;
    std::vector<Row> rows;
    for (;;) {
      MPI_Status status;
      int waiting = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
      if (waiting != 0) {
        serve(status, pool, rows);  // each rank has one request at most waiting: this ends
        continue;
      }
      if (!rows.empty() || std::chrono::steady_clock::now() >= until) return rows;
      std::this_thread::sleep_for(kProbeInterval);
    }
  }

  bool finished() const override { return active_ == 0; }

 private:
  void serve(const MPI_Status& status, WorkerPool& pool, std::vector<Row>& rows) {
    const std::string text = receive_bytes(status);
    if (status.MPI_TAG == kError) throw ComputationError("MPI rank " + std::to_string(status.MPI_SOURCE) + ": " + text);
    const std::vector<Task> chunk = take_chunk(pool, chunk_runs_);
    send_tasks(chunk, status.MPI_SOURCE);
    if (chunk.empty()) --active_;
    decode_rows(text, rows);
  }

  int active_;  // ranks not yet told that no task is left
  long chunk_runs_;
};

/// The rows of `chunk`, computed on `jobs` threads, one after another (row_codec.hpp).
std::string compute_chunk(const StudyDescription& description, const std::vector<Task>& chunk, int jobs) {
  const TaskList tasks(chunk);
  WorkerPool pool(description, tasks, static_cast<int>(std::min<std::size_t>(std::max(jobs, 1), chunk.size())));
  std::string text;
  while (!pool.finished()) {
    if (const std::optional<Row> row = pool.next_within(std::chrono::milliseconds(20))) {
      append_row(*row, text);
    }
  }
  return text;
}

}  // namespace

MpiWorld::MpiWorld() {
  if (launched_ranks() == 0) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // worker threads make no MPI calls
  initialized_ = true;
  if (provided < MPI_THREAD_FUNNELED)
    throw ComputationError("the MPI library does not support threads beside MPI calls (MPI_THREAD_FUNNELED)");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (initialized_) MPI_Finalize();
}

void MpiWorld::share_description(const std::optional<std::string>& canonical) const {
  if (size_ == 1) return;
  long length = canonical ? static_cast<long>(canonical->size()) : -1;
  MPI_Bcast(&length, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  if (canonical) MPI_Bcast(const_cast<char*>(canonical->data()), static_cast<int>(length), MPI_BYTE, 0, MPI_COMM_WORLD);
}

std::optional<std::string> MpiWorld::receive_description() const {
  long length = -1;
  MPI_Bcast(&length, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  if (length < 0) return std::nullopt;
  std::string canonical(static_cast<std::size_t>(length), '\0');
  MPI_Bcast(canonical.data(), static_cast<int>(length), MPI_BYTE, 0, MPI_COMM_WORLD);
  return canonical;
}

void MpiWorld::abort(int status) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, status);
}

StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, const MpiShare& share, const MpiWorld& world) {
  if (world.size() == 1) return run_study(description, dir, options);
  MpiWorkers workers(world.size(), share.chunk_runs);
  return run_study(description, dir, options, share.rank0_jobs, &workers);
}

void serve_study(const std::string& canonical, int jobs, const MpiWorld&) {
  try {
    const StudyDescription description = parse_study_description(canonical, "the description of MPI rank 0", {});
    std::string rows;  // empty: the first request
    for (;;) {
      send_bytes(rows, 0, kRequest);
      const std::vector<Task> chunk = receive_tasks();
      if (chunk.empty()) return;
      rows = compute_chunk(description, chunk, jobs);
    }
  } catch (const std::exception& error) {  // rank 0 ends the study with the message
    send_bytes(error.what(), 0, kError);
  } catch (...) {
    send_bytes("an exception that is not a std::exception", 0, kError);
  }
}

#else  // a build without MPI: one rank, and several refused

MpiWorld::MpiWorld() {
  if (launched_ranks() > 1)
    throw InputError(
        "an MPI launcher started " + std::to_string(launched_ranks()) +
        " ranks, but this whipple was built without MPI (WHIPPLE_MPI=OFF): each rank would run the whole study");
}

MpiWorld::~MpiWorld() = default;
void MpiWorld::share_description(const std::optional<std::string>&) const {}
std::optional<std::string> MpiWorld::receive_description() const { return std::nullopt; }
void MpiWorld::abort(int) const {}

StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, const MpiShare&, const MpiWorld&) {
  return run_study(description, dir, options);
}

void serve_study(const std::string&, int, const MpiWorld&) {}

#endif

}  // namespace whipple::study
