// Opening parameter files, with failures reported as ParameterError naming the path.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <string>

namespace whipple {

/// The file at `path`, open for reading.
/// @throws ParameterError (unreadable_file) naming the path and the reason
std::ifstream open_for_reading(const std::filesystem::path& path);

/// The whole of `in` as text fit to parse: at most kMaxParameterFileBytes (a measured
/// bicycle's file is about 1 kB), not empty, UTF-8.
/// @throws ParameterError naming `source`: unreadable_file on a read error, not_text otherwise
inline constexpr std::size_t kMaxParameterFileBytes = 1 << 20;
std::string read_parameter_text(std::istream& in, const std::string& source);

/// Creates or truncates the file at `path` and lets `write` fill it.
/// @throws ParameterError (unwritable_file) naming the path if it cannot be opened or written
void write_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

}  // namespace whipple
