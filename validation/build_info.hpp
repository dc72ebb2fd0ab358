// What the report says about the whipple that produced it.
#pragma once

#include <string>

namespace whipple::validation {

/// The project version (CMake's PROJECT_VERSION).
std::string whipple_version();

/// The git commit of the source tree at configure time (a commit re-runs the configure
/// step), with " (modified)" when tracked files differed from it at configure time;
/// "unknown" without git.
std::string source_commit();

/// The current UTC time, ISO 8601 ("2026-12-13T15:00:00Z").
std::string utc_now();

}  // namespace whipple::validation
