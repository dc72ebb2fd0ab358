// What every fuzz target checks beyond "no crash, no leak, no undefined behaviour" (which
// libFuzzer and the sanitizers watch): a refusal is a ParameterError in one line; a loaded
// set, written back and read again, is the same set.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>

#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_set.hpp"

namespace whipple::fuzz {

/// Stops the run (libFuzzer then saves the input) with `what` on stderr.
[[noreturn]] inline void fail(const char* what) {
  std::fprintf(stderr, "fuzz check failed: %s\n", what);
  std::abort();
}

inline void require_one_line(const char* message) {
  if (std::strpbrk(message, "\n\r") != nullptr) fail("a refusal's message has a line break");
}

/// Every value and uncertainty the same double (bit for bit: -0 and 0 differ).
inline void require_same_parameters(const ParameterSet& a, const ParameterSet& b) {
  for (const ParameterField& field : kParameterFields) {
    const double x = a.values.*field.member, y = b.values.*field.member;
    if (std::memcmp(&x, &y, sizeof x) != 0) fail("a value changed in the round trip");
    const std::optional<double> sx = a.uncertainty(field.member), sy = b.uncertainty(field.member);
    if (sx.has_value() != sy.has_value() || (sx && std::memcmp(&*sx, &*sy, sizeof(double)) != 0))
      fail("an uncertainty changed in the round trip");
  }
}

/// One fuzz input through a reader, read(std::istream&, source) -> ParameterSet, and the
/// writer of its format, write(std::ostream&, const ParameterSet&).
template <class Read, class Write>
int check_reader(const std::uint8_t* data, std::size_t size, Read read, Write write) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  ParameterSet set;
  try {
    set = read(in, "input");
  } catch (const ParameterError& error) {
    require_one_line(error.what());
    return 0;
  }
  std::stringstream written;
  write(written, set);
  const ParameterSet again = read(written, "written");
  require_same_parameters(set, again);
  if (again.name != set.name) fail("the name changed in the round trip");
  return 0;
}

}  // namespace whipple::fuzz
