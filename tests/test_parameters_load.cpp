// load_bicycle (whipple/core/load_bicycle.hpp) and the shipped data: built-in names, file paths,
// the data's bicycles by name, bad specs, and every measured bicycle in data/bicycles.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_parameters_expect.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/parameters_text.hpp"

namespace whipple {
namespace {

using test::expect_parameter_error;

const std::filesystem::path kBicycles = whipple::data_directory() / "bicycles";

// Every parameter file in data/bicycles (all *.txt but the license), so that a new file is
// tested without touching this test.
std::vector<std::string> measured_bicycle_files() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kBicycles)) {
    const std::filesystem::path& path = entry.path();
    if (path.extension() == ".txt" && path.stem().string().rfind("LICENSE", 0) != 0)
      files.push_back(path.filename().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The uncertainty written after `field = value+/-` in the file at `path`, read with a plain
// string search independent of the reader under test.
std::optional<double> uncertainty_in_file(const std::filesystem::path& path, const std::string& field) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + " = ", 0) == 0) {
      const std::size_t sign = line.find("+/-");
      if (sign == std::string::npos) return std::nullopt;
      return parse_number(line.substr(sign + 3));
    }
  return std::nullopt;
}

// The value written after `field = ` in the file at `path` (before any "+/-"), read with a plain
// string search independent of the reader under test.
std::optional<double> value_in_file(const std::filesystem::path& path, const std::string& field) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + " = ", 0) == 0) {
      const std::string rest = line.substr(field.size() + 3);
      return parse_number(rest.substr(0, rest.find("+/-")));
    }
  return std::nullopt;
}

TEST(parametersLoad, BuiltInNames) {
  EXPECT_EQ(load_bicycle("benchmark"), benchmark_bicycle());
  EXPECT_EQ(load_bicycle("simplified"), simplified_benchmark_bicycle());
}

TEST(parametersLoad, BuiltInBenchmarkEqualsBicycleParametersFile) {
  // Table 1 typed into builtin_bicycles.cpp and BicycleParameters' file of the same bicycle
  // parse to the same doubles (lam = 0.314159265358979323846 rounds to pi/10).
  const ParameterSet file = load_bicycle((kBicycles / "BenchmarkBenchmark.txt").string());
  EXPECT_EQ(file.values, benchmark_bicycle().values);
  EXPECT_EQ(file.uncertainties, benchmark_bicycle().uncertainties);
  EXPECT_EQ(file.name, "BenchmarkBenchmark");
}

TEST(parametersLoad, JsonAndTextPathsNamedAfterStem) {
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("whipple-load-test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  ParameterSet set = simplified_benchmark_bicycle();
  write_parameters_text_file(folder / "mine.txt", set);
  write_parameters_json_file(folder / "other.json", set);
  ParameterSet from_text = load_bicycle((folder / "mine.txt").string());
  EXPECT_EQ(from_text.name, "mine");
  from_text.name = set.name;
  EXPECT_EQ(from_text, set);
  EXPECT_EQ(load_bicycle((folder / "other.json").string()), set);  // JSON carries its name
  std::filesystem::remove_all(folder);
}

TEST(parametersLoad, DataBicycleByNameIsItsFileFieldByField) {
  const std::filesystem::path file = kBicycles / "FisherBenchmark.txt";
  for (const char* name : {"Fisher", "FisherBenchmark"}) {
    const ParameterSet set = load_bicycle(name);
    EXPECT_EQ(set.name, "FisherBenchmark") << name;
    // Exact: the file's 12 digits parse to the nearest double, as parse_number parses them here.
    for (const ParameterField& field : kParameterFields) {
      EXPECT_EQ(std::optional(set.values.*field.member), value_in_file(file, std::string(field.name))) << field.name;
      EXPECT_EQ(set.uncertainty(field.member), uncertainty_in_file(file, std::string(field.name))) << field.name;
    }
    EXPECT_EQ(set, load_bicycle(file.string())) << name;
  }
}

TEST(parametersLoad, EveryDataFileHasItsNameAndNoneIsABuiltInName) {
  std::vector<std::string> expected;
  for (const std::string& file : measured_bicycle_files()) {
    ASSERT_TRUE(file.ends_with("Benchmark.txt")) << file;  // BicycleParameters' naming
    expected.push_back(file.substr(0, file.size() - std::string_view("Benchmark.txt").size()));
  }
  EXPECT_EQ(data_bicycle_names(), expected);
  for (const std::string& name : expected) {
    EXPECT_NE(name, "benchmark");
    EXPECT_NE(name, "simplified");
    const ValidationOptions options{.accept_measured_inertia = true};  // Browser, Yellow
    EXPECT_EQ(load_bicycle(name, options), load_bicycle((kBicycles / (name + "Benchmark.txt")).string(), options));
  }
  // The built-in name wins over the data file of the same bicycle: Table 1 as typed, its name.
  EXPECT_EQ(load_bicycle("benchmark").name, "benchmark");
  EXPECT_EQ(load_bicycle("Benchmark").name, "BenchmarkBenchmark");
}

TEST(parametersLoad, RefusesNameInOtherCaseSuggestingTheData) {
  for (const char* spec : {"fisher", "FISHERBENCHMARK"}) {
    expect_parameter_error([&] { load_bicycle(spec); }, ParameterRule::unknown_bicycle, spec, "");
    try {
      load_bicycle(spec);
    } catch (const ParameterError& error) {
      EXPECT_NE(std::string(error.what()).find("did you mean 'Fisher'? names are case-sensitive"), std::string::npos)
          << error.what();
    }
  }
}

TEST(parametersLoad, RefusesUnknownSpecListingAccepted) {
  for (const char* spec : {"benchmrk", "bicycle.yaml", "", "bicycles/Fisher", "Fisher.json.gz"}) {
    expect_parameter_error([&] { load_bicycle(spec); }, ParameterRule::unknown_bicycle, spec, "");
    try {
      load_bicycle(spec);
    } catch (const ParameterError& error) {
      const std::string message = error.what();
      for (const char* accepted : {"'benchmark'", "'simplified'", ".json", ".txt"})
        EXPECT_NE(message.find(accepted), std::string::npos) << message;
      for (const std::string& name : data_bicycle_names()) EXPECT_NE(message.find(name), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST(parametersLoad, RefusesUnreadableFileNamingPath) {
  const std::string missing = (kBicycles / "NoSuchBicycle.txt").string();
  expect_parameter_error([&] { load_bicycle(missing); }, ParameterRule::unreadable_file, missing, "");
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / ("whipple-dir-test-" + std::to_string(::getpid()) + ".json");
  std::filesystem::create_directories(folder);
  expect_parameter_error([&] { load_bicycle(folder.string()); }, ParameterRule::unreadable_file, folder.string(), "");
  std::filesystem::remove_all(folder);
}

TEST(parametersLoad, TwoMassSkateIsALegalLinearModel) {
  const ParameterSet skate = load_bicycle((kBicycles / "TmsBenchmark.txt").string());
  EXPECT_EQ(skate.values.rR, 0.0);
  EXPECT_EQ(skate.values.rF, 0.0);
  EXPECT_EQ(skate.values.IRyy, 0.0);
  EXPECT_EQ(skate.values.IFyy, 0.0);
  EXPECT_EQ(skate.uncertainty(&BicycleParameters::w), std::nullopt);
}

TEST(parametersLoad, KeepsAbsenceOfUncertainty) {
  const ParameterSet balance = load_bicycle((kBicycles / "Balanceassistv1Benchmark.txt").string());
  EXPECT_EQ(balance.uncertainty(&BicycleParameters::g), std::nullopt);  // given without one
  EXPECT_TRUE(balance.uncertainty(&BicycleParameters::mB).has_value());
}

// Two measured sets break the triangle inequality of Table 1's caption (data/bicycles/README.md
// gives the numbers); no rigid body has such an inertia, so they are refused, naming the
// body's inertia fields, unless ValidationOptions::accept_measured_inertia waives the rule.
struct RefusedBicycle {
  std::string_view file;
  std::string_view fields;
};
constexpr RefusedBicycle kImpossibleInertia[] = {
    {"BrowserBenchmark.txt", "IBxx, IByy, IBzz, IBxz"},
    {"YellowBenchmark.txt", "IHxx, IHyy, IHzz, IHxz"},
};

const RefusedBicycle* refused(const std::string& file) {
  for (const RefusedBicycle& entry : kImpossibleInertia)
    if (entry.file == file) return &entry;
  return nullptr;
}

class parametersMeasured : public testing::TestWithParam<std::string> {};

TEST_P(parametersMeasured, LoadsValidatesAndRoundTrips) {
  const std::filesystem::path path = kBicycles / GetParam();
  ValidationOptions options;
  if (const RefusedBicycle* entry = refused(GetParam())) {
    expect_parameter_error([&] { load_bicycle(path.string()); }, ParameterRule::inertia_triangle, path.string(),
                           entry->fields);
    options.accept_measured_inertia = true;
  }
  const ParameterSet set = load_bicycle(path.string(), options);
  EXPECT_EQ(set.name, path.stem().string());
  for (const ParameterField& field : kParameterFields)  // e.g. Browser's IBxx sigma
    EXPECT_EQ(set.uncertainty(field.member), uncertainty_in_file(path, std::string(field.name))) << field.name;
  // Exact: 17 significant digits and correctly rounded parsing lose nothing.
  std::stringstream text, json;
  write_parameters_text(text, set);
  EXPECT_EQ(read_parameters_text(text, "text", set.name, options), set);
  write_parameters_json(json, set);
  EXPECT_EQ(read_parameters_json(json, "json", "unnamed", options), set);
}

INSTANTIATE_TEST_SUITE_P(dataBicycles, parametersMeasured, testing::ValuesIn(measured_bicycle_files()),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

}  // namespace
}  // namespace whipple
