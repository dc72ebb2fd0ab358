#include "whipple/validation/report.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace whipple::validation {
namespace {

Check make_check(std::string quantity, std::optional<double> paper, double whipple, double digits, double threshold) {
  return {std::move(quantity), paper, whipple, digits, threshold, digits >= threshold};
}

}  // namespace

double error_digits(double scaled_error) {
  if (!std::isfinite(scaled_error)) return 0.0;
  if (scaled_error == 0.0) return kExactDigits;
  return std::clamp(-std::log10(scaled_error), 0.0, kExactDigits);
}

double agreement_digits(double reference, double value) {
  return error_digits(std::abs(value - reference) / std::max(std::abs(reference), 1.0));
}

double printed_threshold(double value, double unit) { return agreement_digits(value, value + unit); }

Check paper_check(std::string quantity, double paper, double whipple, double threshold) {
  return make_check(std::move(quantity), paper, whipple, agreement_digits(paper, whipple), threshold);
}

Check reference_check(std::string quantity, double reference, double whipple, double threshold) {
  return make_check(std::move(quantity), std::nullopt, whipple, agreement_digits(reference, whipple), threshold);
}

Check bound_check(std::string quantity, double value, double limit) {
  return make_check(std::move(quantity), std::nullopt, value, error_digits(std::abs(value)), -std::log10(limit));
}

bool Section::pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass; });
}

double Section::min_digits() const {
  double least = kExactDigits;
  for (const Check& c : checks) least = std::min(least, c.digits);
  return least;
}

bool Report::pass() const {
  return std::all_of(sections.begin(), sections.end(), [](const Section& s) { return s.pass(); });
}

}  // namespace whipple::validation
