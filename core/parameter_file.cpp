#include "core/parameter_file.hpp"

#include <cerrno>
#include <cstring>
#include <string>
#include <system_error>

#include "whipple/core/parameter_error.hpp"

namespace whipple {

namespace {

std::string reason() { return std::strerror(errno); }

}  // namespace

std::ifstream open_for_reading(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw ParameterError(path.string(), "", ParameterRule::unreadable_file, "a directory");
  errno = 0;
  std::ifstream in(path);
  if (!in.is_open())
    throw ParameterError(path.string(), "", ParameterRule::unreadable_file, reason());
  return in;
}

void write_file(const std::filesystem::path& path,
                const std::function<void(std::ostream&)>& write) {
  errno = 0;
  std::ofstream out(path);
  if (!out.is_open())
    throw ParameterError(path.string(), "", ParameterRule::unwritable_file, reason());
  write(out);
  out.flush();
  if (!out)
    throw ParameterError(path.string(), "", ParameterRule::unwritable_file, "write error");
}

}  // namespace whipple
