// A bicycle by the name users give it (the --bicycle option of the whipple command).
#pragma once

#include <string_view>

#include "whipple/core/parameter_set.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

/// "benchmark" (Table 1, the default bicycle), "simplified" (the simplified benchmark of
/// supplementary section 5), or the path of a parameter file ending in ".json" or ".txt"
/// (named after its stem; a JSON file's own "name" takes precedence). Validated, a file with
/// `options` (the built-in bicycles need no waiver).
/// @throws ParameterError naming `spec` and listing what is accepted if it is none of
///         these, naming the path if the file cannot be read, or as the file's reader
ParameterSet load_bicycle(std::string_view spec, const ValidationOptions& options = {});

}  // namespace whipple
