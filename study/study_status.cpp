#include "whipple/study/study_status.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "whipple/common/concat.hpp"

namespace whipple::study {
namespace {

std::filesystem::path lock_file(const std::filesystem::path& dir) { return dir / "study.lock"; }

}  // namespace

StudyWriterLock::StudyWriterLock(const std::filesystem::path& dir) {
  const std::filesystem::path file = lock_file(dir);
  descriptor_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (descriptor_ < 0)
    throw StudyDatabaseError(concat({file.string(), ": cannot make the lock file: ", std::strerror(errno)}));
  if (::flock(descriptor_, LOCK_EX | LOCK_NB) != 0) {
    ::close(descriptor_);
    throw StudyDatabaseError(concat({dir.string(),
                                     ": another whipple process is writing this study; "
                                     "`whipple study status` says how far it is"}));
  }
}

StudyWriterLock::~StudyWriterLock() { ::close(descriptor_); }  // closing releases the lock

StudyStatus study_status(const std::filesystem::path& dir) {
  const StudyDatabase database = StudyDatabase::open(dir);
  StudyStatus status;
  status.identity = database.identity();
  status.runs_done = database.row_counts(status.outcomes, status.boundaries_done);
  // A writer holds the lock exclusively: a shared lock that cannot be had means one is active.
  const int descriptor = ::open(lock_file(dir).c_str(), O_RDONLY | O_CLOEXEC);
  if (descriptor >= 0) {
    status.writer_active = ::flock(descriptor, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(descriptor);
  }
  return status;
}

}  // namespace whipple::study
