// libFuzzer target: the text reader (whipple/core/parameters_text.hpp) on any bytes.
#include "fuzz_checks.hpp"
#include "whipple/core/parameters_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace whipple;
  return fuzz::check_reader(
      data, size, [](std::istream& in, const char* source) { return read_parameters_text(in, source, "fuzzed"); },
      [](std::ostream& out, const ParameterSet& set) { write_parameters_text(out, set); });
}
