// A study spread over MPI ranks (`mpirun -n K whipple study ...`): rank 0 reads the
// description, hands it to the other ranks, writes the database and, if asked to, computes
// rows with worker threads of its own; every other rank computes the chunks of runs rank 0
// hands it (a boundary speed, a search of dozens of runs, alone) on its worker threads and
// returns each chunk's rows in one message with its request for the next. Every row is a
// function of the description and its index alone (study_runs.hpp), so the rows are the same
// as in one process whatever the chunk size, the number of ranks and threads (study_runner.hpp).
// Without MPI in the build (WHIPPLE_MPI off) a process started by an MPI launcher with more
// than one rank is refused.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "whipple/study/study_runner.hpp"

namespace whipple::study {

/// MPI for the length of one study command: initialized when an MPI launcher started this
/// process (its environment says so), finalized at the end. Without a launcher, one rank.
class MpiWorld {
 public:
  /// @throws InputError when a launcher started several ranks of a build without MPI.
  MpiWorld();
  ~MpiWorld();
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }

  /// Rank 0: gives every other rank the description (canonical JSON), or tells them there is
  /// none (nullopt: rank 0 refused it) so that they end.
  void share_description(const std::optional<std::string>& canonical) const;
  /// Ranks > 0: the description rank 0 shares, nullopt when it has none.
  std::optional<std::string> receive_description() const;

  /// Ends every rank at once after an error on this one (MPI_Abort); does nothing with one rank.
  void abort(int status) const;

 private:
  bool initialized_ = false;
  int rank_ = 0;
  int size_ = 1;
};

/// How rank 0 shares a study's work with the other ranks.
struct MpiShare {
  /// The most runs handed to a rank at a time. The rows do not depend on it; larger chunks
  /// mean fewer messages to rank 0, smaller ones less waiting at the end for the last chunks.
  long chunk_runs = 64;
  /// Worker threads of rank 0 beside its serving the other ranks and writing; 0: none.
  int rank0_jobs = 1;
};

/// Rank 0 of `world`: run_study with the other ranks taking chunks of tasks beside
/// share.rank0_jobs threads of rank 0 (in place of options.jobs). With one rank, run_study.
StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, const MpiShare& share, const MpiWorld& world);

/// Ranks > 0 of `world`: computes, on `jobs` worker threads (at least 1), the chunks of runs
/// of the description rank 0 shared (its canonical JSON) that rank 0 hands out, until it says
/// that no task is left. An error is sent to rank 0, which ends the study with it.
void serve_study(const std::string& canonical, int jobs, const MpiWorld& world);

}  // namespace whipple::study
