// Output files are never left half-written: each is written whole to a temporary file in
// the same directory and renamed over its final name (rename is atomic on POSIX).
#pragma once

#include <filesystem>
#include <string_view>

#include "whipple/common/error.hpp"

namespace whipple {

/// A file that could not be written (an input error: the path is the caller's).
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

/// Writes `text` to `path` through a temporary file and a rename.
/// @throws OutputError naming the path when writing or renaming fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace whipple
