// libFuzzer target: the readers of the paper's reference values (whipple/validation/
// paper_values.hpp, what `whipple validate --reference DIR` reads) on any bytes, given to
// each reader as its file. Each input must be refused with a ReferenceDataError in one line or
// read; these files have no writer, so there is no round trip to check.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_checks.hpp"
#include "whipple/validation/paper_values.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace whipple::validation;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto check = [&](auto read) {
    std::istringstream in(text), again(text);
    try {
      read(in, again);
    } catch (const ReferenceDataError& error) {
      whipple::fuzz::require_one_line(error.what());
    }
  };
  check([](std::istream& in, std::istream&) { read_paper_matrices(in, "input"); });
  check([](std::istream& in, std::istream&) { read_characteristic_values(in, "input"); });
  check([](std::istream& in, std::istream& again) { read_eigenvalue_table(in, "input", again, "input"); });
  check([](std::istream& in, std::istream&) { read_section8(in, "input"); });
  return 0;
}
