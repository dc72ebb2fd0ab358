// `whipple study show DIR --run K [--animation FILE.html]`: run K of the study in DIR run
// again from the description its database holds, its row checked against the database's bit
// for bit (cpu_seconds aside: the one field that differs between repetitions), and with
// --animation the run written as its 3D animation page (animation_output.hpp).
#pragma once

#include <string>

#include "study_command.hpp"  // StudyResult

namespace whipple::app {

struct StudyShowOptions {
  std::string dir;        ///< the study's folder
  long run = -1;          ///< --run K: the run's index, 0 ... run_count - 1
  std::string animation;  ///< the page's file; none if empty
};

/// The rerun's outcome on stdout, status 0 when its row is the database's; status
/// kSimulationFailedStatus with a line for stderr (and no page) when it differs.
/// @throws StudyDatabaseError for a folder that holds no study; UsageError (one line) for a
///   run that is not one of the study's or has no row yet, and for --animation of a refused
///   start (no samples); as write_command_animation.
StudyResult study_show_command(const StudyShowOptions& options);

}  // namespace whipple::app
