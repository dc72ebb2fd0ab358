#include "whipple/core/load_bicycle.hpp"

#include <filesystem>
#include <string>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/parameters_text.hpp"

namespace whipple {

ParameterSet load_bicycle(std::string_view spec, const ValidationOptions& options) {
  if (spec == "benchmark") return benchmark_bicycle();
  if (spec == "simplified") return simplified_benchmark_bicycle();
  const std::filesystem::path path{std::string(spec)};
  if (path.extension() == ".json") return read_parameters_json_file(path, options);
  if (path.extension() == ".txt") return read_parameters_text_file(path, options);
  throw ParameterError(std::string(spec), "", ParameterRule::unknown_bicycle,
                       "expected 'benchmark', 'simplified', or the path of a .json or .txt "
                       "parameter file");
}

}  // namespace whipple
