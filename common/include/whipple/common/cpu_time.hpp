// Processor time of the calling thread: what one run cost even while other threads run
// others (std::clock counts the whole process).
#pragma once

#include <time.h>

namespace whipple {

/// Seconds of processor time the calling thread has used (POSIX CLOCK_THREAD_CPUTIME_ID).
inline double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

}  // namespace whipple
