#include "reference_data.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple::test {
namespace {

const std::filesystem::path kData(whipple::data_directory());

}  // namespace

validation::PaperMatrices reference_matrices(std::string_view file) {
  return validation::read_paper_matrices(kData / "reference" / file);
}

validation::PaperEigenvalueTable reference_eigenvalue_table(std::string_view weave_file, std::string_view real_file) {
  return validation::read_eigenvalue_table(kData / "reference" / weave_file, kData / "reference" / real_file);
}

validation::PaperCharacteristicValues reference_characteristic_values(std::string_view file) {
  return validation::read_characteristic_values(kData / "reference" / file);
}

const TestBicycles& test_bicycles() {
  static const TestBicycles bicycles = [] {
    TestBicycles out{{benchmark_bicycle(), simplified_benchmark_bicycle()}, {}};
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(kData / "bicycles"))
      if (entry.path().extension() == ".txt" && entry.path().stem().string().find("LICENSE") != 0)
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const std::filesystem::path& file : files) {
      out.loaded.push_back(load_bicycle(file.string(), {.accept_measured_inertia = true}));
      if (!inertia_violations(out.loaded.back()).empty()) out.measured_inertia.push_back(file.filename().string());
    }
    return out;
  }();
  return bicycles;
}

const ParameterSet& test_bicycle(std::string_view name) {
  for (const ParameterSet& bicycle : test_bicycles().loaded)
    if (bicycle.name == name) return bicycle;
  throw std::runtime_error(std::string(name) + ": no such test bicycle");
}

}  // namespace whipple::test
