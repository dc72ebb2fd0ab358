// The validation report's model: checks (one compared quantity each), grouped in sections,
// and the figures drawn beside them. Agreement is counted in digits:
//   digits = -log10(|whipple - reference| / scale),  scale = max(|reference|, 1),
// that is, significant digits for values of magnitude 1 or more and decimal places for
// values near 0 (where a relative error would be meaningless).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace whipple::validation {

/// Digits reported for an exact agreement (a double carries about 16).
inline constexpr double kExactDigits = 16.0;

/// The digits of an error already divided by its scale: -log10(scaled_error), clamped to
/// [0, kExactDigits]; kExactDigits for 0, and 0 for NaN or infinity (no agreement). The one
/// definition of digits: every agreement and bound in whipple is counted with it.
double error_digits(double scaled_error);

/// error_digits(|value - reference| / max(|reference|, 1)).
double agreement_digits(double reference, double value);

/// The digits a value printed to `unit` (0.01 for "1.60") carries: agreement_digits of an
/// error of one `unit` (for a value the paper qualifies with "about"), or pass unit / 2 for
/// a value rounded to its last digit.
double printed_threshold(double value, double unit);

/// One compared quantity.
struct Check {
  std::string quantity;         ///< what is compared, with its unit and source
  std::optional<double> paper;  ///< the value the paper prints; empty where it prints none
  double whipple{};             ///< whipple's value
  double digits{};              ///< digits of agreement (see the file comment)
  double threshold{};           ///< the digits it must reach
  bool pass{};                  ///< digits >= threshold
};

/// whipple's value against the paper's printed value.
Check paper_check(std::string quantity, double paper, double whipple, double threshold);

/// whipple's value against a reference whipple computes itself (another method, or a
/// symmetry); the quantity text names the reference. The paper prints no value.
Check reference_check(std::string quantity, double reference, double whipple, double threshold);

/// A quantity that should be 0 (a residual or an error): digits = -log10(|value|) and it
/// passes when |value| <= limit (threshold = -log10(limit)). The paper prints no value.
Check bound_check(std::string quantity, double value, double limit);

/// A group of checks that reproduces one table, equation or run of the paper.
struct Section {
  std::string name;  ///< e.g. "Table 2 (b): weave eigenvalues, benchmark"
  std::string note;  ///< where the values come from, why the thresholds
  std::vector<Check> checks;

  bool pass() const;
  double min_digits() const;  ///< the least digits of any check (kExactDigits if none)
};

/// A titled block of text (a bicycle's parameters in the text format).
struct NamedText {
  std::string name;
  std::string text;
};

/// Every section and figure of one validation run.
struct Report {
  std::string whipple_version;
  std::string commit;  ///< git commit of the source tree, or "unknown"
  std::string date;    ///< UTC, ISO 8601
  std::vector<Section> sections;
  std::vector<std::string> figures;  ///< file names of the figures, relative to the output dir
  /// The section 8 run's animation page (docs/animation.md), relative to the output dir; empty
  /// when it was not written.
  std::string animation_page;
  /// Why the animation page was not written (one line: three.js missing); empty when it was.
  std::string animation_page_missing;
  std::vector<std::string> notes;     ///< tolerances of the runs, what is left out and why
  std::vector<NamedText> parameters;  ///< the parameters of each bicycle used

  bool pass() const;
};

}  // namespace whipple::validation
