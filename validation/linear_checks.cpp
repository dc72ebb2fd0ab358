#include "linear_checks.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::validation {
namespace {

// Slots of EigenAnalysis::pairs (whipple/linear/eigen_analysis.hpp): for v >= v_d slot 0 is the weave
// root with Im > 0, slot 2 capsize, slot 3 castering; at v = 0 slots 0, 1 hold +lambda_s1,
// +lambda_s2 and slots 2, 3 hold -lambda_s1, -lambda_s2.
constexpr int kWeave = 0, kCapsize = 2, kCastering = 3;

void add_matrix(Section& section, const char* name, const char* unit, const Eigen::Matrix2d& paper,
                const Eigen::Matrix2d& whipple) {
  static const std::array<const char*, 2> q{"phi", "delta"};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      std::string quantity = name;
      quantity += '[';
      quantity += q[i];
      quantity += ',';
      quantity += q[j];
      quantity += "] [";
      quantity += unit;
      quantity += ']';
      section.checks.push_back(paper_check(quantity, paper(i, j), whipple(i, j), kPrintedDigitsThreshold));
    }
  }
}

Section matrix_section(std::string name, const PaperMatrices& paper, const BicycleParameters& bicycle) {
  const LinearModel model = linear_model(bicycle);
  Section section{std::move(name),
                  concat({"The paper's values: ", paper.source, ". whipple's: Appendix A, linear/appendix_a.cpp."}),
                  {}};
  add_matrix(section, "M", "kg m^2", paper.M, model.M);
  add_matrix(section, "K0", "kg m", paper.K0, model.K0);
  add_matrix(section, "K2", "kg", paper.K2, model.K2);
  add_matrix(section, "C1", "kg m", paper.C1, model.C1);
  return section;
}

Section characteristic_section(const PaperCharacteristicValues& paper) {
  const BicycleParameters bicycle = benchmark_bicycle().values;
  const LinearModel model = linear_model(bicycle);
  const CriticalSpeeds speeds = critical_speeds(model, bicycle.g);
  Section section{"Table 2 (a): characteristic speeds and eigenvalues, benchmark",
                  concat({"The paper's values: ", paper.source,
                          ". whipple's: whipple/linear/critical_speeds.hpp (bracketing, then Brent or Newton to "
                          "machine precision) and eigen_analysis at those speeds."}),
                  {}};
  const double T = kPrintedDigitsThreshold;
  const EigenAnalysis at_rest = eigen_analysis(model, 0.0, bicycle.g);
  section.checks.push_back(
      paper_check("lambda_s1 (v = 0, +) [1/s]", paper.lambda_s1, at_rest.pairs[0].value.real(), T));
  section.checks.push_back(
      paper_check("lambda_s1 (v = 0, -) [1/s]", -paper.lambda_s1, at_rest.pairs[kCapsize].value.real(), T));
  section.checks.push_back(
      paper_check("lambda_s2 (v = 0, +) [1/s]", paper.lambda_s2, at_rest.pairs[1].value.real(), T));
  section.checks.push_back(
      paper_check("lambda_s2 (v = 0, -) [1/s]", -paper.lambda_s2, at_rest.pairs[kCastering].value.real(), T));
  // A speed the search does not find is reported as NaN: it then fails with 0 digits.
  const double nan = std::nan("");
  section.checks.push_back(paper_check("v_d [m/s]", paper.v_d, speeds.v_d.value_or(nan), T));
  section.checks.push_back(paper_check("lambda_d [1/s]", paper.lambda_d, speeds.lambda_d.value_or(nan), T));
  section.checks.push_back(paper_check("v_w [m/s]", paper.v_w, speeds.v_w.value_or(nan), T));
  const EigenAnalysis at_vw = eigen_analysis(model, speeds.v_w.value_or(nan), bicycle.g);
  section.checks.push_back(
      paper_check("Re lambda_w (weave at v_w) [1/s]", paper.lambda_w_re, at_vw.pairs[kWeave].value.real(), T));
  section.checks.push_back(
      paper_check("Im lambda_w (weave at v_w) [1/s]", paper.lambda_w_im, speeds.omega_w.value_or(nan), T));
  section.checks.push_back(paper_check("v_c [m/s]", paper.v_c, speeds.v_c.value_or(nan), T));
  const EigenAnalysis at_vc = eigen_analysis(model, speeds.v_c.value_or(nan), bicycle.g);
  section.checks.push_back(
      paper_check("lambda_capsize at v_c [1/s]", paper.lambda_c, at_vc.pairs[kCapsize].value.real(), T));
  return section;
}

Section weave_section(std::string name, const PaperEigenvalueTable& table, const BicycleParameters& bicycle) {
  const LinearModel model = linear_model(bicycle);
  Section section{
      std::move(name),
      concat({"The paper's values: ", table.weave_source, ". whipple's: eigen_analysis, the weave root with Im > 0."}),
      {}};
  for (const PaperEigenvalueRow& row : table.rows) {
    const EigenAnalysis analysis = eigen_analysis(model, row.v, bicycle.g);
    const std::string at = concat({" (v = ", format_short(row.v), " m/s) [1/s]"});
    if (!row.weave) {
      // The paper prints "-": no oscillatory root. Every |Im lambda| must then be 0.
      double largest = 0.0;
      for (const Eigenpair& pair : analysis.pairs) largest = std::max(largest, std::abs(pair.value.imag()));
      section.checks.push_back(bound_check(concat({"largest |Im lambda|, no weave", at}), largest, 1e-13));
      continue;
    }
    const std::complex<double> weave = analysis.pairs[kWeave].value;
    section.checks.push_back(
        paper_check(concat({"Re lambda_weave", at}), row.weave->real(), weave.real(), kPrintedDigitsThreshold));
    section.checks.push_back(
        paper_check(concat({"Im lambda_weave", at}), row.weave->imag(), weave.imag(), kPrintedDigitsThreshold));
  }
  return section;
}

Section real_root_section(std::string name, const PaperEigenvalueTable& table, const BicycleParameters& bicycle) {
  const LinearModel model = linear_model(bicycle);
  Section section{std::move(name),
                  concat({"The paper's values: ", table.real_source,
                          ". whipple's: eigen_analysis, the capsize and castering roots (at v = 0 the "
                          "pendulum pairs +-lambda_s1, +-lambda_s2)."}),
                  {}};
  const double T = kPrintedDigitsThreshold;
  for (const PaperEigenvalueRow& row : table.rows) {
    const EigenAnalysis analysis = eigen_analysis(model, row.v, bicycle.g);
    const std::string at = concat({" (v = ", format_short(row.v), " m/s) [1/s]"});
    // A "+-" row lists a pendulum pair; the falling roots are in slots 0 and 1.
    const double capsize = row.plus_minus ? -std::abs(row.capsize) : row.capsize;
    const double castering = row.plus_minus ? -std::abs(row.castering) : row.castering;
    section.checks.push_back(
        paper_check(concat({"lambda_capsize", at}), capsize, analysis.pairs[kCapsize].value.real(), T));
    section.checks.push_back(
        paper_check(concat({"lambda_castering", at}), castering, analysis.pairs[kCastering].value.real(), T));
    if (row.plus_minus) {
      section.checks.push_back(
          paper_check(concat({"+lambda_capsize (falling)", at}), -capsize, analysis.pairs[0].value.real(), T));
      section.checks.push_back(
          paper_check(concat({"+lambda_castering (falling)", at}), -castering, analysis.pairs[1].value.real(), T));
    }
  }
  return section;
}

/// The largest distance from a root at -v to the nearest negated root at v, scaled as in
/// agreement_digits.
double mirror_error(const LinearModel& model, double v, double g) {
  const EigenAnalysis forward = eigen_analysis(model, v, g);
  const EigenAnalysis backward = eigen_analysis(model, -v, g);
  double worst = 0.0;
  for (const Eigenpair& b : backward.pairs) {
    double nearest = INFINITY;
    for (const Eigenpair& f : forward.pairs) nearest = std::min(nearest, std::abs(b.value + f.value));
    worst = std::max(worst, nearest / std::max(std::abs(b.value), 1.0));
  }
  return worst;
}

}  // namespace

std::vector<Section> matrix_sections(const PaperValues& paper) {
  return {matrix_section("(6.1)-(6.4): M, K0, K2, C1 of the benchmark bicycle", paper.benchmark_matrices,
                         benchmark_bicycle().values),
          matrix_section("Supplementary section 5: M, K0, K2, C1 of the simplified benchmark",
                         paper.simplified_matrices, simplified_benchmark_bicycle().values)};
}

std::vector<Section> eigenvalue_sections(const PaperValues& paper) {
  const BicycleParameters benchmark = benchmark_bicycle().values;
  const BicycleParameters simplified = simplified_benchmark_bicycle().values;
  return {characteristic_section(paper.characteristic),
          weave_section("Table 2 (b): weave eigenvalues, benchmark", paper.benchmark_eigenvalues, benchmark),
          real_root_section("Table 2 (c): capsize and castering eigenvalues, benchmark", paper.benchmark_eigenvalues,
                            benchmark),
          weave_section("Table 3: weave eigenvalues, simplified benchmark", paper.simplified_eigenvalues, simplified),
          real_root_section("Table 4: capsize and castering eigenvalues, simplified benchmark",
                            paper.simplified_eigenvalues, simplified)};
}

Section symmetry_section() {
  Section section{"Symmetry of (6.5): eigenvalues at -v are minus those at v",
                  "Section 6(b): if (v, lambda) solves (6.5), so does (-v, -lambda). The paper prints "
                  "no value; the check is the largest scaled distance from a root at -v to the "
                  "nearest negated root at v. Limit 1e-13: both sets are computed to about 1e-15 "
                  "(Schur form, Newton-polished), with a factor 100 for the conditioning of the 4x4 "
                  "eigenproblem.",
                  {}};
  const std::array<std::pair<const char*, BicycleParameters>, 2> bicycles{
      {{"benchmark", benchmark_bicycle().values}, {"simplified", simplified_benchmark_bicycle().values}}};
  for (const auto& [name, bicycle] : bicycles) {
    const LinearModel model = linear_model(bicycle);
    for (int k = 1; k <= 10; ++k) {
      const double v = k;
      section.checks.push_back(bound_check(concat({name, ": lambda(-v) + lambda(v), v = ", format_short(v), " m/s"}),
                                           mirror_error(model, v, bicycle.g), 1e-13));
    }
  }
  return section;
}

}  // namespace whipple::validation
