// Shared by the linear tests: the paper's printed values read from data/reference/*.json
// (see data/reference/README.md for the layout), and the bicycles the tests run on.
#pragma once

#include <gtest/gtest.h>

#include <cctype>
#include <complex>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/core/parameter_set.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::test {

/// The required threshold for every printed value: 13 significant digits, absolute 1e-13
/// where the value is below 1 in magnitude (matrices_near's scaled error). Why not tighter:
/// the paper prints about 15 significant digits (rounding up to 5e-15) and says its results
/// "may differ from the fifteenth digit on" with the order of the arithmetic; 1e-13 leaves
/// a factor 20 above the printed rounding for the rounding of both computations.
constexpr double kPrintedTolerance = 1e-13;

/// M, C1, K0, K2 as printed, with the file's "source".
struct ReferenceMatrices {
  std::string source;
  LinearModel model;
};

/// A printed real cell: `value`, or "± value" when `plus_minus`.
struct RealCell {
  double value{};
  bool plus_minus{};
};

/// One row of Table 2(b) or Table 3: the weave pair Re ± i Im, or none ("–").
struct WeaveRow {
  double v{};
  std::optional<std::complex<double>> weave;  ///< Re + i Im, Im > 0
};

/// One row of Table 2(c) or Table 4.
struct RealRow {
  double v{};
  RealCell capsize;
  RealCell castering;
};

template <class Row>
struct ReferenceTable {
  std::string source;
  std::vector<Row> rows;
};

/// Table 2(a).
struct ReferenceCriticalValues {
  std::string source;
  double lambda_s1{};   ///< ± lambda_s1 at v = 0
  double lambda_s2{};   ///< ± lambda_s2 at v = 0
  double v_d{}, lambda_d{};
  double v_w{}, lambda_w_re{}, lambda_w_im{};  ///< lambda_w = re ± i im
  double v_c{}, lambda_c{};
};

/// Readers of data/reference/<file>. @throws std::runtime_error (naming the file) if it
/// cannot be read, has no "source", or does not have the expected layout.
ReferenceMatrices reference_matrices(std::string_view file);
ReferenceTable<WeaveRow> reference_weave_table(std::string_view file);
ReferenceTable<RealRow> reference_real_table(std::string_view file);
ReferenceCriticalValues reference_critical_values(std::string_view file);

/// The bicycles the linear tests run on: the built-in benchmark and simplified benchmark,
/// then each parameter file of data/bicycles that loads, in file-name order; the file
/// names of those refused (with a ParameterError; test_parameters_load checks why).
struct TestBicycles {
  std::vector<ParameterSet> loaded;
  std::vector<std::string> refused;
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
