#include "whipple/study/study_mpi.hpp"

#include <cstdlib>
#include <string>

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

enum Tag : int { kRequest = 1, kTask = 2, kError = 3 };  // kRequest: a row (or nothing) and a request

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

/// The message `status` announces, received.
std::string receive_text(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

/// {boundary, index}; index -1: no task left.
void send_task(const std::optional<Task>& task, int to) {
  const long message[2] = {task && task->boundary ? 1L : 0L, task ? task->index : -1L};
  MPI_Send(message, 2, MPI_LONG, to, kTask, MPI_COMM_WORLD);
}

/// The other ranks, seen from rank 0.
class MpiWorkers : public RemoteWorkers {
 public:
  explicit MpiWorkers(int size) : active_(size - 1) {}

  std::optional<Row> poll(WorkerPool& pool, bool wait) override {
    MPI_Status status;
    if (wait) {
      MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    } else {
      int waiting = 0;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &waiting, &status);
      if (waiting == 0) return std::nullopt;
    }
    const std::string text = receive_text(status);
    if (status.MPI_TAG == kError) throw ComputationError("MPI rank " + std::to_string(status.MPI_SOURCE) + ": " + text);
    const std::optional<Task> task = pool.take();
    send_task(task, status.MPI_SOURCE);
    if (!task) --active_;
    if (text.empty()) return std::nullopt;  // the rank's first request
    return decode_row(text);
  }

  bool finished() const override { return active_ == 0; }

 private:
  int active_;  // ranks not yet told that no task is left
};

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
  if (canonical) MPI_Bcast(const_cast<char*>(canonical->data()), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
}

std::optional<std::string> MpiWorld::receive_description() const {
  long length = -1;
  MPI_Bcast(&length, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  if (length < 0) return std::nullopt;
  std::string canonical(static_cast<std::size_t>(length), '\0');
  MPI_Bcast(canonical.data(), static_cast<int>(length), MPI_CHAR, 0, MPI_COMM_WORLD);
  return canonical;
}

void MpiWorld::abort(int status) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, status);
}

StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, const MpiWorld& world) {
  if (world.size() == 1) return run_study(description, dir, options);
  MpiWorkers workers(world.size());
  return run_study(description, dir, options, &workers);
}

void serve_study(const std::string& canonical, const MpiWorld&) {
  try {
    const StudyDescription description = parse_study_description(canonical, "the description of MPI rank 0", {});
    std::string row;  // empty: the first request
    for (;;) {
      send_text(row, 0, kRequest);
      long message[2] = {0, -1};
      MPI_Recv(message, 2, MPI_LONG, 0, kTask, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (message[1] < 0) return;
      row = encode_row(compute_row(description, {message[0] == 1, message[1]}));
    }
  } catch (const std::exception& error) {  // rank 0 ends the study with the message
    send_text(error.what(), 0, kError);
  } catch (...) {
    send_text("an exception that is not a std::exception", 0, kError);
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
                         const StudyRunOptions& options, const MpiWorld&) {
  return run_study(description, dir, options);
}

void serve_study(const std::string&, const MpiWorld&) {}

#endif

}  // namespace whipple::study
