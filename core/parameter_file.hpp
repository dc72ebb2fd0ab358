// Opening parameter files, with failures reported as ParameterError naming the path.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>

namespace whipple {

/// The file at `path`, open for reading.
/// @throws ParameterError (unreadable_file) naming the path and the reason
std::ifstream open_for_reading(const std::filesystem::path& path);

/// Creates or truncates the file at `path` and lets `write` fill it.
/// @throws ParameterError (unwritable_file) naming the path if it cannot be opened or written
void write_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace whipple
