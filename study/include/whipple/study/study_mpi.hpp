// A study spread over MPI ranks (`mpirun -n K whipple study ...`): rank 0 reads the
// description, hands it to the other ranks, writes the database and computes rows with its
// own worker threads; every other rank computes the rows rank 0 hands it, one at a time. The
// rows are the same as in one process (study_runner.hpp). Without MPI in the build
// (WHIPPLE_MPI off) a process started by an MPI launcher with more than one rank is refused.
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

/// Rank 0 of `world`: run_study with the other ranks taking tasks beside the local threads.
StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options, const MpiWorld& world);

/// Ranks > 0 of `world`: computes the rows of the description rank 0 shared (its canonical
/// JSON) that rank 0 hands out, until it says that no task is left. An error is sent to
/// rank 0, which ends the study with it.
void serve_study(const std::string& canonical, const MpiWorld& world);

}  // namespace whipple::study
