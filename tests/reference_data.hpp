// Shared by the linear tests: the paper's printed values from data/reference/*.json (see
// data/reference/README.md for the layout), and the bicycles the tests run on.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/core/parameter_set.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/validation/paper_values.hpp"

namespace whipple::test {

/// The required threshold for every printed value: 13 significant digits, absolute 1e-13
/// where the value is below 1 in magnitude (matrices_near's scaled error). Why not tighter:
/// the paper prints about 15 significant digits (rounding up to 5e-15) and says its results
/// "may differ from the fifteenth digit on" with the order of the arithmetic; 1e-13 leaves
/// a factor 20 above the printed rounding for the rounding of both computations.
constexpr double kPrintedTolerance = 1e-13;

/// The paper's values of data/reference/<file>, read by whipple::validation's readers.
/// @throws validation::ReferenceDataError (naming the file) if a file cannot be read or does
/// not have the expected layout.
validation::PaperMatrices reference_matrices(std::string_view file);
/// A weave table (Table 2(b) or 3) joined row by row with its real-root table (2(c) or 4).
validation::PaperEigenvalueTable reference_eigenvalue_table(std::string_view weave_file, std::string_view real_file);
validation::PaperCharacteristicValues reference_characteristic_values(std::string_view file);

/// The bicycles the linear tests run on: the built-in benchmark and simplified benchmark,
/// then each parameter file of data/bicycles, in file-name order, loaded with
/// ValidationOptions::accept_measured_inertia; the file names of those that need it (their
/// measured inertias break the triangle inequality: test_parameters_measured_inertia).
struct TestBicycles {
  std::vector<ParameterSet> loaded;
  std::vector<std::string> measured_inertia;
};
const TestBicycles& test_bicycles();
/// The loaded test bicycle named `name`. @throws std::runtime_error if there is none.
const ParameterSet& test_bicycle(std::string_view name);

/// Test-parameter names from bicycle names (gtest allows only letters, digits and '_').
inline std::string bicycle_name(const ::testing::TestParamInfo<ParameterSet>& info) {
  std::string name = info.param.name;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

}  // namespace whipple::test

namespace whipple {
/// gtest prints a test parameter with this (found by ADL): the bicycle's name, not its bytes.
inline void PrintTo(const ParameterSet& set, std::ostream* out) { *out << set.name; }
}  // namespace whipple
