// Output files are never left half-written: each is written to a temporary file in the same
// directory and renamed over its final name (rename is atomic on POSIX).
#pragma once

#include <filesystem>
#include <fstream>
#include <string_view>

#include "whipple/common/error.hpp"

namespace whipple {

/// A file that could not be written (an input error: the path is the caller's).
class OutputError : public InputError {
 public:
  using InputError::InputError;
};

/// A file written piece by piece, in constant memory, that appears under its name only
/// whole: commit() renames the temporary file over it; a writer destroyed uncommitted
/// (an exception on the way) removes its temporary file.
class AtomicFileWriter {
 public:
  /// @throws OutputError naming the path and the system's reason when its temporary file cannot be opened.
  explicit AtomicFileWriter(const std::filesystem::path& path);
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;
  ~AtomicFileWriter();

  void write(std::string_view text);
  /// @throws OutputError naming the path when writing or renaming failed.
  void commit();

 private:
  [[noreturn]] void fail(int error_number) const;

  std::filesystem::path path_, temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Writes `text` to `path` through a temporary file and a rename.
/// @throws OutputError naming the path when writing or renaming fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace whipple
