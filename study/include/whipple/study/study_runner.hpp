// Runs a study into its database: the missing boundary speeds and runs, on worker threads,
// the rows committed in batches as they finish (study_database.hpp). Rows depend on the
// description and their index alone (study_runs.hpp), so the number of workers and the order
// in which they finish change nothing but the processor times.
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <string>

#include "whipple/study/study_database.hpp"
#include "whipple/study/study_description.hpp"

namespace whipple::study {

/// How far a study has come: rows present of rows in all, and this invocation's pace.
struct StudyProgress {
  long done{};      ///< rows present (runs and boundary speeds), earlier ones included
  long total{};     ///< rows of the whole study
  long done_now{};  ///< rows finished by this invocation
  /// Of those, the rows committed: rows are committed in batches, every batch_rows rows or
  /// 100 ms after the oldest uncommitted one, whichever comes first; a study killed now keeps
  /// these.
  long committed_now{};
  double seconds{};  ///< wall time since this invocation started [s]
};

struct StudyRunOptions {
  int jobs = 0;         ///< worker threads; 0: one per core (std::thread::hardware_concurrency)
  bool resume = false;  ///< continue the study the folder holds (refused if it differs)
  /// The most rows committed together; a batch is also committed 100 ms after its oldest row
  /// arrived. 0 counts as 1.
  std::size_t batch_rows = 1000;
  /// Called on the calling thread after each row received (under MPI, after each chunk of
  /// rows a rank returns: study_mpi.hpp).
  std::function<void(const StudyProgress&)> progress;
  /// Asked on the calling thread after each row (or chunk) received whether to stop; true
  /// commits the rows received and stops the study there (the rows in flight are dropped;
  /// resume goes on from those committed). Empty: never. For a caller that lets its user
  /// stop a study (Ctrl-C in Python).
  std::function<bool()> interrupt;
};

/// What one invocation did.
struct StudyRunReport {
  long total{};                                ///< rows of the whole study
  long done_before{};                          ///< rows present when it started
  long done_now{};                             ///< rows it added
  std::array<long, kOutcomeCount> outcomes{};  ///< runs of the whole study per Outcome (by its value)
  double seconds{};                            ///< wall time [s]
  double cpu_seconds{};                        ///< processor time of the rows it added [s]
  bool interrupted{};                          ///< stopped by StudyRunOptions::interrupt before the last row
};

/// The identity a new database of `description` records (its canonical JSON and hash,
/// version, commit, row counts, the linear critical speeds of its bicycles).
StudyIdentity study_identity(const StudyDescription& description);

/// Runs what `dir`'s database lacks of `description`, creating the database (and `dir`) when
/// there is none.
/// @throws StudyDatabaseError when `dir` holds a study and options.resume is false, when the
///   study it holds differs from `description` (its canonical JSON, or a row's hash), or
///   when the database cannot be written.
StudyRunReport run_study(const StudyDescription& description, const std::filesystem::path& dir,
                         const StudyRunOptions& options);

}  // namespace whipple::study
