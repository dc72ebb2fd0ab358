#include "whipple/common/installation.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"

namespace whipple {

std::filesystem::path share_directory() {
  if (const char* given = std::getenv("WHIPPLE_SHARE_DIR"); given != nullptr && *given != '\0') {
    const std::filesystem::path folder(given);
    if (!std::filesystem::is_directory(folder))
      throw InputError("WHIPPLE_SHARE_DIR: '" + folder.string() + "' is not a folder");
    return folder;
  }
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  const std::filesystem::path folder = (program.parent_path() / ".." / "share" / "whipple").lexically_normal();
  if (error || !std::filesystem::is_directory(folder))
    throw InputError("whipple's data not found: '" + folder.string() +
                     "' (beside the running program) is not a folder; set WHIPPLE_SHARE_DIR to the "
                     "share/whipple folder of an installed whipple");
  return folder;
}

std::filesystem::path data_directory() { return share_directory() / "data"; }

std::filesystem::path three_directory() {
  const char* given = std::getenv("WHIPPLE_THREE_DIR");
  const bool set = given != nullptr && *given != '\0';
  const std::filesystem::path folder(set ? given : "/usr/share/javascript/three");
  if (!std::filesystem::is_regular_file(folder / "three.min.js"))
    throw InputError(concat({set ? "WHIPPLE_THREE_DIR: '" : "three.js not found: '", folder.string(),
                             "' holds no three.min.js; install Debian's libjs-three or set WHIPPLE_THREE_DIR to a "
                             "folder with three.min.js and examples/js/controls/OrbitControls.js"}));
  return folder;
}

}  // namespace whipple
