#include "scratch_directory.hpp"

#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

#include <stdlib.h>
#include <unistd.h>

#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"

namespace whipple::app {

ScratchDirectory::ScratchDirectory() {
  std::error_code error;
  std::filesystem::path base = std::filesystem::temp_directory_path(error);
  if (error) base = "/tmp";
  std::string pattern = (base / "whipple-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw OutputError(concat({"cannot make a temporary folder in ", base.string()}));
  path_ = pattern;
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ignored;  // nothing more can be done about a folder that will not go
  std::filesystem::remove_all(path_, ignored);
}

void check_output_folder(const std::filesystem::path& output) {
  const std::filesystem::path folder = output.parent_path().empty() ? "." : output.parent_path();
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error))
    throw OutputError(concat({"cannot write ", output.string(), ": no folder ", folder.string()}));
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw OutputError(concat({"cannot write ", output.string(), ": the folder ", folder.string(), " is not writable"}));
}

void copy_file_atomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  std::ifstream in(from, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw OutputError(concat({"cannot read ", from.string()}));
  write_file_atomically(to, bytes);
}

}  // namespace whipple::app
