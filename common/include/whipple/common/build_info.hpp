// What whipple says of itself in what it writes (the validation report, a study's database).
#pragma once

#include <string>

namespace whipple {

/// The project version (CMake's PROJECT_VERSION).
std::string whipple_version();

/// The git commit of the source tree at configure time (a commit re-runs the configure
/// step), with " (modified)" when tracked files differed from it at configure time;
/// "unknown" without git.
std::string source_commit();

/// The current UTC time, ISO 8601 ("2026-12-13T15:00:00Z").
std::string utc_now();

}  // namespace whipple
