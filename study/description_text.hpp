// What the readers, the rules and the canonical form of a study description share: the
// JSON type, the bounds on a description's size, and its messages ("<source>: <field>:
// <rule>", fields written as JSON paths).
#pragma once

#include <array>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "whipple/common/concat.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/validate_parameters.hpp"
#include "whipple/study/study_description.hpp"

namespace whipple::study::detail {

// Ordered, so that the grid's axes keep the order they are written in.
using Json = nlohmann::ordered_json;

inline constexpr long kMaxRuns = 100'000'000;
// Each bicycle gets its critical speeds computed and its own figures; the bound also keeps
// a long "vary" range from filling memory with copies.
inline constexpr std::size_t kMaxBicycles = 10'000;

inline constexpr std::array kPushes{StartQuantity::lean, StartQuantity::steer, StartQuantity::lean_rate,
                                    StartQuantity::steer_rate};

/// "<source>: <field>: <rule>", or "<source>: <rule>" for the document as a whole.
[[noreturn]] inline void fail(const std::string& source, std::string_view field, std::string_view rule) {
  if (field.empty()) throw StudyDescriptionError(concat({source, ": ", rule}));
  throw StudyDescriptionError(concat({source, ": ", field, ": ", rule}));
}

/// What the description's bicycles are validated with: the triangle inequality of principal
/// moments waived by "accept_measured_inertia".
inline ValidationOptions bicycle_validation(const StudyDescription& description) {
  return {.accept_measured_inertia = description.accept_measured_inertia};
}

/// `error` naming the description's waiver if it waives the error's rule.
inline ParameterError with_waiver_hint(const ParameterError& error) {
  return with_measured_inertia_hint(error,
                                    "\"accept_measured_inertia\": true (whipple study --accept-measured-inertia)");
}

inline std::string member_path(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : concat({parent, ".", key});
}

inline std::string element_path(std::string_view parent, std::size_t index) {
  return concat({parent, "[", std::to_string(index), "]"});
}

inline std::string joined(std::initializer_list<std::string_view> names) {
  std::string text;
  for (std::string_view name : names) text += text.empty() ? std::string(name) : concat({", ", name});
  return text;
}

template <class Quantities>
inline std::string quantity_names(const Quantities& quantities) {
  std::string text;
  for (StartQuantity quantity : quantities) text += concat({text.empty() ? "" : ", ", to_string(quantity)});
  return text;
}

inline std::string parameter_names() {
  std::string text;
  for (const ParameterField& field : kParameterFields) text += concat({text.empty() ? "" : ", ", field.name});
  return text;
}

}  // namespace whipple::study::detail
