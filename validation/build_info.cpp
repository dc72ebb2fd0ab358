#include "validation/build_info.hpp"

#include <array>
#include <cstdio>
#include <ctime>

#include "validation/concat.hpp"

namespace whipple::validation {
namespace {

/// The first line `command` prints, or "" when it fails.
std::string first_line(const std::string& command) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return "";
  std::array<char, 256> buffer{};
  std::string line;
  if (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) line = buffer.data();
  const bool ok = ::pclose(pipe) == 0;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return ok ? line : "";
}

}  // namespace

std::string whipple_version() { return WHIPPLE_VERSION; }

std::string source_commit() {
  const std::string git = "git -C '" WHIPPLE_SOURCE_DIR "' ";
  std::string commit = first_line(git + "rev-parse HEAD 2>/dev/null");
  if (commit.empty()) {
    commit = WHIPPLE_CONFIGURE_COMMIT;
    return commit.empty() ? "unknown" : concat({commit, " (at configure time)"});
  }
  if (!first_line(git + "status --porcelain --untracked-files=no 2>/dev/null").empty()) commit += " (modified)";
  return commit;
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace whipple::validation
