// The progress of a study on stderr: a bar redrawn in place on a terminal (runs done of
// total, runs per second, time left), otherwise a plain line every ten seconds.
#pragma once

#include <chrono>

#include "whipple/study/study_runner.hpp"

namespace whipple::app {

class ProgressMeter {
 public:
  ProgressMeter();
  /// Shows `progress` if enough time has passed since the last time it did.
  void update(const study::StudyProgress& progress);
  /// Shows the last progress and ends the bar's line.
  void finish();

 private:
  void show(const study::StudyProgress& progress);
  bool terminal_;
  std::chrono::steady_clock::time_point last_shown_{};
  study::StudyProgress last_{};
  bool shown_ = false;
};

}  // namespace whipple::app
