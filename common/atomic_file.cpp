#include "whipple/common/atomic_file.hpp"

#include <system_error>

#include <unistd.h>

#include "whipple/common/concat.hpp"

namespace whipple {

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path& path) : path_(path), temporary_(path) {
  temporary_ += ".tmp-";
  temporary_ += std::to_string(::getpid());
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError(concat({"cannot write ", temporary_.string()}));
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
  out_.close();
  if (!out_) throw OutputError(concat({"cannot write ", temporary_.string()}));
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) throw OutputError(concat({"cannot rename ", temporary_.string(), " to ", path_.string()}));
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  AtomicFileWriter file(path);
  file.write(text);
  file.commit();
}

}  // namespace whipple
