#include "whipple/core/load_bicycle.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <system_error>

#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/parameters_text.hpp"

namespace whipple {
namespace {

// BicycleParameters names its parameter files <Name>Benchmark.txt (data/bicycles/README.md).
constexpr std::string_view kDataSuffix = "Benchmark.txt";

std::filesystem::path data_bicycles_folder() { return data_directory() / "bicycles"; }

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
  });
}

/// What load_bicycle accepts, for the refusal of `spec`: the data's names listed, a name that
/// differs from one only in case pointed out.
std::string accepted_specs(std::string_view spec) {
  std::string names;
  std::string same_but_case;
  try {
    for (const std::string& name : data_bicycle_names()) {
      names.append(names.empty() ? "" : ", ").append(name);
      if (equal_ignoring_case(spec, name) || equal_ignoring_case(spec, name + "Benchmark")) same_but_case = name;
    }
  } catch (const InputError& error) {
    names = error.what();
  }
  return concat(
      {same_but_case.empty() ? "" : concat({"did you mean '", same_but_case, "'? names are case-sensitive; "}),
       "expected 'benchmark', 'simplified', a measured bicycle of whipple's data by name (", names,
       ", each also as <name>Benchmark), or the path of a .json or .txt parameter file"});
}

}  // namespace

std::vector<std::string> data_bicycle_names() {
  const std::filesystem::path folder = data_bicycles_folder();
  std::error_code error;
  std::filesystem::directory_iterator entries(folder, error);
  if (error) throw InputError(concat({"whipple's measured bicycles: cannot read the folder '", folder.string(), "'"}));
  std::vector<std::string> names;
  for (const auto& entry : entries) {
    const std::string file = entry.path().filename().string();
    if (file.size() > kDataSuffix.size() && file.ends_with(kDataSuffix))
      names.push_back(file.substr(0, file.size() - kDataSuffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

ParameterSet load_bicycle(std::string_view spec, const ValidationOptions& options) {
  if (spec == "benchmark") return benchmark_bicycle();
  if (spec == "simplified") return simplified_benchmark_bicycle();
  const std::filesystem::path path{std::string(spec)};
  if (path.extension() == ".json") return read_parameters_json_file(path, options);
  if (path.extension() == ".txt") return read_parameters_text_file(path, options);
  if (!spec.empty() && !path.has_extension() && path == path.filename())  // a name, not a path
    for (const std::string& name : data_bicycle_names())
      if (spec == name || spec == name + "Benchmark")
        return read_parameters_text_file(data_bicycles_folder() / concat({name, kDataSuffix}), options);
  throw ParameterError(std::string(spec), "", ParameterRule::unknown_bicycle, accepted_specs(spec));
}

}  // namespace whipple
