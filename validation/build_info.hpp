// What the report says about the whipple that produced it.
#pragma once

#include <string>

namespace whipple::validation {

/// The project version (CMake's PROJECT_VERSION).
std::string whipple_version();

/// The git commit of the source tree, read at run time with `git rev-parse HEAD` (the
/// commit at configure time goes stale with every commit), with " (modified)" when tracked
/// files differ from it; the configure-time commit when git cannot be run; else "unknown".
std::string source_commit();

/// The current UTC time, ISO 8601 ("2026-12-13T15:00:00Z").
std::string utc_now();

}  // namespace whipple::validation
