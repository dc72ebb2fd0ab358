// The JSON format: {"name": "...", "parameters": {"w": 1.02, "c": {"value": 0.08,
// "uncertainty": 0.001}, ...}}. Each parameter is a plain number or a value/uncertainty
// object; names as in kParameterFields (and the text format); "name" is optional.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "whipple/core/parameter_set.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

/// Reads and validates one parameter set from `in`. Its name is the document's "name",
/// or `default_name` if it has none.
/// @param source names the input in error messages (usually the file path)
/// @param options what validate() waives
/// @throws ParameterError naming the source, field (its JSON path) and rule: input that is
///         empty, larger than 1 MiB or not UTF-8; malformed JSON; a number outside the range
///         of a double (overflow, or underflow to a subnormal); a value of the wrong type; a
///         name with control characters; a missing, repeated (also detected, though JSON
///         parsers usually keep the last) or unknown name; a symmetry key that disagrees; or
///         any rule of validate() not waived
ParameterSet read_parameters_json(std::istream& in, std::string_view source, std::string default_name,
                                  const ValidationOptions& options = {});

/// Reads the file at `path`; default name: the file's stem.
/// @throws ParameterError as read_parameters_json, or if the file cannot be read
ParameterSet read_parameters_json_file(const std::filesystem::path& path, const ValidationOptions& options = {});

/// Writes `set` with all 26 fields in table order and 17 significant digits (value objects
/// where the uncertainty is known, plain numbers otherwise): read_parameters_json gives
/// `set` back exactly.
void write_parameters_json(std::ostream& out, const ParameterSet& set);

/// write_parameters_json to the file at `path`.
/// @throws ParameterError if the file cannot be written
void write_parameters_json_file(const std::filesystem::path& path, const ParameterSet& set);

}  // namespace whipple
