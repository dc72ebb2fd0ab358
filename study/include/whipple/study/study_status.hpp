// What a study's folder holds, read while the study runs or after it stopped: its rows done
// and its outcomes so far (SQL aggregates over the WAL database, as any reader sees them),
// and whether a whipple process is writing it (the writer's lock on the folder's lock file).
#pragma once

#include <array>
#include <filesystem>

#include "whipple/study/study_database.hpp"

namespace whipple::study {

/// Held by the process that writes a study, for as long as it does: an exclusive advisory
/// lock (flock) on `study.lock` in the study's folder, which the system releases when the
/// process ends however it ends (SIGKILL included).
class StudyWriterLock {
 public:
  /// @throws StudyDatabaseError when another process writes the study (or the lock file
  ///   cannot be made).
  explicit StudyWriterLock(const std::filesystem::path& dir);
  StudyWriterLock(const StudyWriterLock&) = delete;
  StudyWriterLock& operator=(const StudyWriterLock&) = delete;
  ~StudyWriterLock();

 private:
  int descriptor_ = -1;
};

struct StudyStatus {
  StudyIdentity identity;
  long runs_done{};                            ///< run rows committed
  long boundaries_done{};                      ///< boundary rows committed
  std::array<long, kOutcomeCount> outcomes{};  ///< committed runs per Outcome (by its value)
  bool writer_active{};                        ///< a process holds the study's writer lock
};

/// The status of the study in `dir`. @throws StudyDatabaseError as StudyDatabase::open.
StudyStatus study_status(const std::filesystem::path& dir);

}  // namespace whipple::study
