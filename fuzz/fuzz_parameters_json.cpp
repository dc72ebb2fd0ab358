// libFuzzer target: the JSON reader (whipple/core/parameters_json.hpp) on any bytes.
#include "fuzz_checks.hpp"
#include "whipple/core/parameters_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace whipple;
  return fuzz::check_reader(
      data, size, [](std::istream& in, const char* source) { return read_parameters_json(in, source, "fuzzed"); },
      [](std::ostream& out, const ParameterSet& set) { write_parameters_json(out, set); });
}
