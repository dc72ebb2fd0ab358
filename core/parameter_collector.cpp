#include "parameter_collector.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "nearest_name.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

namespace {

// Keys that BicycleParameters writes but this model fixes by symmetry: each must equal
// `partner` (or 0 when partner is null).
struct SymmetryKey {
  std::string_view name;
  double BicycleParameters::*partner;
  std::string_view reason;
};

constexpr std::array<SymmetryKey, 4> kSymmetryKeys{{
    {"IRzz", &BicycleParameters::IRxx, "the model's rear wheel is axisymmetric (A 6)"},
    {"IFzz", &BicycleParameters::IFxx, "the model's front wheel is axisymmetric (A 6)"},
    {"yB", nullptr, "the model is laterally symmetric"},
    {"yH", nullptr, "the model is laterally symmetric"},
}};

const SymmetryKey* find_symmetry_key(std::string_view name) {
  for (const SymmetryKey& key : kSymmetryKeys)
    if (key.name == name) return &key;
  return nullptr;
}

// BicycleParameters computes IRzz and yB through other arithmetic than IRxx (rotating
// measured tensors, locating mass centres) and prints about 12 significant digits, so a
// value that agrees to a relative 1e-12 is the model's value as printed; a real asymmetry
// is many orders larger. A lateral offset is relative to the wheel base w.
constexpr double kSymmetryTolerance = 1e-12;

}  // namespace

ParameterCollector::ParameterCollector(std::string source, const ValidationOptions& options)
    : source_(std::move(source)), options_(options) {}

std::vector<std::string_view> ParameterCollector::accepted_names() {
  std::vector<std::string_view> names;
  for (const ParameterField& field : kParameterFields) names.push_back(field.name);
  for (const SymmetryKey& key : kSymmetryKeys) names.push_back(key.name);
  return names;
}

std::string ParameterCollector::suggestion(std::string_view name, const std::vector<std::string_view>& candidates) {
  return "did you mean '" + std::string(nearest_name(name, candidates)) + "'?";
}

void ParameterCollector::add(std::string_view name, double value, std::optional<double> sigma,
                             std::optional<std::size_t> line) {
  // A subnormal number has lost digits to underflow: no measured value is one.
  for (const auto& [number, what] : {std::pair{value, "value"}, std::pair{sigma.value_or(0.0), "uncertainty"}}) {
    if (std::fpclassify(number) == FP_SUBNORMAL)
      throw ParameterError(source_, std::string(name), ParameterRule::out_of_range,
                           std::string(what) + " " + format_exact(number), line);
  }
  const auto repeated = [&](std::optional<std::size_t> first) {
    return ParameterError(source_, std::string(name), ParameterRule::repeated_field,
                          first ? "first given on line " + std::to_string(*first) : "", line);
  };
  if (const ParameterField* field = find_field(name)) {
    const std::size_t i = field_index(field->member);
    if (given_[i]) throw repeated(line_[i]);
    given_[i] = true;
    line_[i] = line;
    set_.values.*field->member = value;
    set_.uncertainties[i] = sigma;
    return;
  }
  if (find_symmetry_key(name) != nullptr) {
    const auto same = [&](const auto& entry) { return entry.first == name; };
    if (const auto it = std::find_if(symmetric_.begin(), symmetric_.end(), same); it != symmetric_.end())
      throw repeated(it->second.line);
    symmetric_.emplace_back(find_symmetry_key(name)->name, Symmetric{value, line});
    return;
  }
  throw ParameterError(source_, std::string(name), ParameterRule::unknown_field, suggestion(name, accepted_names()),
                       line);
}

ParameterSet ParameterCollector::finish(std::string name) const {
  std::string missing;
  for (std::size_t i = 0; i < kParameterCount; ++i)
    if (!given_[i]) missing += (missing.empty() ? "" : ", ") + std::string(kParameterFields[i].name);
  if (!missing.empty())
    throw ParameterError(source_, missing, ParameterRule::missing_field,
                         "all 26 names, the 25 of Table 1 and g, must be given");

  for (const auto& [key_name, given] : symmetric_) {
    const SymmetryKey& key = *find_symmetry_key(key_name);
    const double model = key.partner ? set_.values.*key.partner : 0.0;
    const double scale = key.partner ? std::abs(model) : set_.values.w;
    if (std::abs(given.value - model) <= kSymmetryTolerance * scale) continue;
    const std::string required =
        key.partner ? std::string(field_of(key.partner).name) + " = " + format_short(model) : "0";
    throw ParameterError(source_, std::string(key.name), ParameterRule::symmetry_mismatch,
                         std::string(key.name) + " = " + format_short(given.value) + " must equal " + required + ": " +
                             std::string(key.reason),
                         given.line);
  }

  ParameterSet set = set_;
  set.name = std::move(name);
  validate(set, source_, options_);
  return set;
}

}  // namespace whipple
