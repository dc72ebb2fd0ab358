// The text format of BicycleParameters' <Name>Benchmark.txt files: one `name = value` or
// `name = value+/-sigma` per line, names as in kParameterFields, any order; blank lines
// and `#` comments allowed. IRzz, IFzz, yB and yH are accepted where they agree with the
// model's symmetry.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "whipple/core/parameter_set.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

/// Reads and validates one parameter set named `name` from `in`.
/// @param source names the input in error messages (usually the file path)
/// @param options what validate() waives
/// @throws ParameterError naming the source, line, field and rule: input that is empty,
///         larger than 1 MiB or not UTF-8; a malformed line or number; a number outside the
///         range of a double (overflow, or underflow to a subnormal); a missing, repeated or
///         unknown name; a symmetry key that disagrees; or any rule of validate() not waived
ParameterSet read_parameters_text(std::istream& in, std::string_view source, std::string name,
                                  const ValidationOptions& options = {});

/// Reads the file at `path`; the set is named after the file's stem.
/// @throws ParameterError as read_parameters_text, or if the file cannot be read
ParameterSet read_parameters_text_file(const std::filesystem::path& path, const ValidationOptions& options = {});

/// Writes all 26 fields in table order with 17 significant digits (and +/-sigma where
/// known), after a `#` comment naming the set: read_parameters_text gives `set` back exactly.
void write_parameters_text(std::ostream& out, const ParameterSet& set);

/// write_parameters_text to the file at `path`.
/// @throws ParameterError if the file cannot be written
void write_parameters_text_file(const std::filesystem::path& path, const ParameterSet& set);

}  // namespace whipple
