#include "whipple/core/parameter_file.hpp"

#include <cerrno>
#include <cstring>
#include <istream>
#include <optional>
#include <string>
#include <system_error>

#include "whipple/common/printable_text.hpp"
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
  if (!in.is_open()) throw ParameterError(path.string(), "", ParameterRule::unreadable_file, reason());
  return in;
}

std::string read_parameter_text(std::istream& in, const std::string& source) {
  std::string text;
  char chunk[4096];
  while (text.size() <= kMaxParameterFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw ParameterError(source, "", ParameterRule::unreadable_file, "read error");
  if (text.empty()) throw ParameterError(source, "", ParameterRule::not_text, "the input is empty");
  if (text.size() > kMaxParameterFileBytes)
    throw ParameterError(source, "", ParameterRule::not_text, "larger than 1 MiB, far more than any parameter file");
  if (const std::optional<std::size_t> at = invalid_utf8_at(text))
    throw ParameterError(source, "", ParameterRule::not_text, "byte " + std::to_string(*at) + " is not UTF-8");
  return text;
}

void write_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  errno = 0;
  std::ofstream out(path);
  if (!out.is_open()) throw ParameterError(path.string(), "", ParameterRule::unwritable_file, reason());
  write(out);
  out.flush();
  if (!out) throw ParameterError(path.string(), "", ParameterRule::unwritable_file, "write error");
}

}  // namespace whipple
