#include "linearization_checks.hpp"

#include <array>
#include <complex>
#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/validation/linearization_check.hpp"

namespace whipple::validation {
namespace {

/// One compared number: its name, the reference and whipple's value.
struct Candidate {
  std::string name;
  double reference{};
  double value{};
};

/// The candidate with the fewest agreeing digits.
const Candidate& worst(const std::vector<Candidate>& candidates) {
  const Candidate* worst = &candidates.front();
  for (const Candidate& c : candidates) {
    if (agreement_digits(c.reference, c.value) < agreement_digits(worst->reference, worst->value)) worst = &c;
  }
  return *worst;
}

std::vector<Candidate> entries(const Eigen::Matrix2d& reference, const Eigen::Matrix2d& value) {
  static const std::array<const char*, 2> q{"phi", "delta"};
  std::vector<Candidate> out;
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) out.push_back({concat({"[", q[i], ",", q[j], "]"}), reference(i, j), value(i, j)});
  }
  return out;
}

/// The paper's four roots of one table row, with their names, in the order matched_eigenvalues
/// pairs them.
std::vector<std::pair<std::string, std::complex<double>>> paper_roots(const PaperEigenvalueRow& row) {
  if (row.plus_minus || !row.weave) {
    const double s1 = std::abs(row.capsize), s2 = std::abs(row.castering);
    return {{"+lambda_capsize", s1}, {"+lambda_castering", s2}, {"lambda_capsize", -s1}, {"lambda_castering", -s2}};
  }
  return {{"lambda_weave", *row.weave},
          {"conj lambda_weave", std::conj(*row.weave)},
          {"lambda_capsize", row.capsize},
          {"lambda_castering", row.castering}};
}

Section linearization_section(const std::string& bicycle_name, const BicycleParameters& bicycle,
                              const PaperEigenvalueTable& table, DifferentiationMethod method) {
  const bool automatic = method == DifferentiationMethod::automatic;
  const double T = automatic ? kAutomaticDigitsThreshold : kFiniteDifferenceDigitsThreshold;
  std::vector<double> speeds;
  for (const PaperEigenvalueRow& row : table.rows) speeds.push_back(row.v);
  const LinearizationCheck check = check_linearization(bicycle, speeds, method);
  Section section{
      concat({"Numerical linearization by ", automatic ? "automatic differentiation" : "finite differences", ", ",
              bicycle_name}),
      concat({"The nonlinear Newton-Euler model (nonlinear/) linearized about upright straight running at the "
              "table's speeds and two values of g (whipple/nonlinear/linearization_fit.hpp), M, C1, K0, K2 fitted; "
              "each matrix's least-agreeing entry against Appendix A, then the eigenvalues of the numerical A "
              "against ",
              table.weave_source, " and ", table.real_source,
              " (the least-agreeing part of the four roots). Threshold ",
              automatic ? "12 digits: exact derivatives leave only round-off."
                        : "8 digits: central differences with Richardson extrapolation err by about eps^(4/5), "
                          "amplified by the recovery of M, C, K and the fit."}),
      {}};
  const std::array<std::pair<const char*, std::pair<const Eigen::Matrix2d*, const Eigen::Matrix2d*>>, 4> matrices{
      {{"M", {&check.analytic.M, &check.numerical.fit.M}},
       {"C1", {&check.analytic.C1, &check.numerical.fit.C1}},
       {"K0", {&check.analytic.K0, &check.numerical.fit.K0}},
       {"K2", {&check.analytic.K2, &check.numerical.fit.K2}}}};
  for (const auto& [name, pair] : matrices) {
    const std::vector<Candidate> all = entries(*pair.first, *pair.second);
    const Candidate& c = worst(all);
    section.checks.push_back(
        reference_check(concat({name, c.name, ", least-agreeing entry, against Appendix A"}), c.reference, c.value, T));
  }
  section.checks.push_back(bound_check("relative residual of the fit of (5.3) over v and g",
                                       check.numerical.fit.relative_residual, kFitResidualLimit));
  section.checks.push_back(bound_check("largest coupling to the ignorable coordinates and the speed (section 4(c))",
                                       check.numerical.max_coupling_to_ignorable, kCouplingLimit));
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const auto roots = paper_roots(table.rows[k]);
    std::array<std::complex<double>, 4> reference;
    for (std::size_t j = 0; j < 4; ++j) reference[j] = roots[j].second;
    const auto matched = matched_eigenvalues(check.numerical.state_spaces[k].A, reference);
    std::vector<Candidate> parts;
    for (std::size_t j = 0; j < 4; ++j) {
      parts.push_back({concat({"Re ", roots[j].first}), reference[j].real(), matched[j].real()});
      if (reference[j].imag() != 0.0)
        parts.push_back({concat({"Im ", roots[j].first}), reference[j].imag(), matched[j].imag()});
    }
    const Candidate& c = worst(parts);
    section.checks.push_back(
        paper_check(concat({c.name, " (v = ", format_short(table.rows[k].v), " m/s), least-agreeing root [1/s]"}),
                    c.reference, c.value, T));
  }
  return section;
}

}  // namespace

std::vector<Section> linearization_sections(const PaperValues& paper) {
  std::vector<Section> sections;
  for (const DifferentiationMethod method :
       {DifferentiationMethod::finite_differences, DifferentiationMethod::automatic}) {
    sections.push_back(
        linearization_section("benchmark", benchmark_bicycle().values, paper.benchmark_eigenvalues, method));
    sections.push_back(linearization_section("simplified benchmark", simplified_benchmark_bicycle().values,
                                             paper.simplified_eigenvalues, method));
  }
  return sections;
}

}  // namespace whipple::validation
