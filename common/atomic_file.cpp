#include "whipple/common/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include <unistd.h>

#include "whipple/common/concat.hpp"

namespace whipple {

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  std::filesystem::path temporary = path;
  temporary += ".tmp-";
  temporary += std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw OutputError(concat({"cannot write ", temporary.string()}));
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw OutputError(concat({"cannot rename ", temporary.string(), " to ", path.string()}));
  }
}

}  // namespace whipple
