#include "whipple/common/atomic_file.hpp"

#include <cerrno>
#include <system_error>

#include <unistd.h>

#include "whipple/common/concat.hpp"

namespace whipple {

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path) : path_(path), temporary_(path) {
  temporary_ += ".tmp-";
  temporary_ += std::to_string(::getpid());
  errno = 0;
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) fail(errno);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFileWriter::write(std::string_view text) {
  out_.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void AtomicFileWriter::commit() {
  errno = 0;
  out_.close();
  if (!out_) fail(errno);
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error)
    throw OutputError(concat({"cannot write ", path_.string(), ": renaming ", temporary_.filename().string(),
                              " over it failed (", error.message(), ")"}));
  committed_ = true;
}

void AtomicFileWriter::fail(int error_number) const {
  // The user named path_, not the temporary file beside it: the reason is the system's (errno
  // as the file stream's open or close left it, where the library sets it).
  const std::string reason = error_number != 0 ? std::generic_category().message(error_number) : "write failed";
  throw OutputError(concat({"cannot write ", path_.string(), ": ", reason}));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFileWriter file(path);
  file.write(text);
  file.commit();
}

}  // namespace whipple
