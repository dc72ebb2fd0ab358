// A bicycle by the name users give it (the --bicycle option of the whipple command).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "whipple/core/parameter_set.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

/// The measured bicycles of whipple's data (data_directory() / "bicycles": BicycleParameters'
/// files <Name>Benchmark.txt) by their names, <Name> ("Fisher" for FisherBenchmark.txt), sorted.
/// @throws InputError as data_directory() when whipple's data is not found
std::vector<std::string> data_bicycle_names();

/// "benchmark" (Table 1, the default bicycle), "simplified" (the simplified benchmark of
/// supplementary section 5), the path of a parameter file ending in ".json" or ".txt" (named
/// after its stem; a JSON file's own "name" takes precedence), or a measured bicycle of whipple's
/// data by name: "Fisher" or "FisherBenchmark" for data/bicycles/FisherBenchmark.txt, case as in
/// the file's name (its ParameterSet is the file's, named "FisherBenchmark"). The built-in names
/// are tried first; the data's names start in upper case, so none is one of them. Validated, a
/// file with `options` (the built-in bicycles need no waiver).
/// @throws ParameterError naming `spec` and listing what is accepted (the data's names among it)
///         if it is none of these, naming the path if the file cannot be read, or as the file's
///         reader; InputError as data_directory() for a name when whipple's data is not found
ParameterSet load_bicycle(std::string_view spec, const ValidationOptions& options = {});

}  // namespace whipple
