// A private folder for the files a command hands to the plot script (its data, the drawn
// figure or video before it is moved to the name asked for), removed with all it holds when
// the command is done.
#pragma once

#include <filesystem>

namespace whipple::app {

class ScratchDirectory {
 public:
  /// A new folder in the system's temporary folder, readable only by this user.
  /// @throws OutputError when it cannot be made.
  ScratchDirectory();
  ~ScratchDirectory();
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Refuses, before anything is drawn, an output whose folder does not exist or cannot be
/// written: the figure or video would be drawn in vain.
/// @throws OutputError "cannot write PATH: ..." naming the folder.
void check_output_folder(const std::filesystem::path& output);

/// The file `from` (a drawn figure or video) copied whole to `to` (through a temporary file
/// and a rename, as write_file_atomically: never half-written).
/// @throws OutputError naming the path that cannot be read or written.
void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace whipple::app
