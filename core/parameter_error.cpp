#include "whipple/core/parameter_error.hpp"

#include <utility>

namespace whipple {

std::string_view describe(ParameterRule rule) {
  switch (rule) {
    case ParameterRule::not_finite:
      return "value must be a finite number";
    case ParameterRule::out_of_range:
      return "number outside the range of a double (0, or a magnitude from 2.2250738585072014e-308 "
             "to 1.7976931348623157e308)";
    case ParameterRule::negative_mass:
      return "a mass must not be negative";
    case ParameterRule::negative_radius:
      return "a wheel radius must not be negative";
    case ParameterRule::negative_inertia:
      return "an inertia tensor's principal moments must not be negative";
    case ParameterRule::inertia_triangle:
      return "no principal moment of inertia may exceed the sum of the other two (Table 1)";
    case ParameterRule::wheel_axial_inertia:
      return "a wheel's axial inertia must not exceed twice its diametral inertia";
    case ParameterRule::steer_tilt_range:
      return "the steer axis tilt must lie strictly between -pi/2 and pi/2";
    case ParameterRule::wheel_base:
      return "the wheel base must be positive";
    case ParameterRule::no_mass:
      return "the bicycle has no mass at all";
    case ParameterRule::negative_gravity:
      return "gravity must not be negative";
    case ParameterRule::zero_radius_spin:
      return "a wheel of zero radius must have zero axial inertia";
    case ParameterRule::negative_uncertainty:
      return "a standard uncertainty must not be negative";
    case ParameterRule::malformed_line:
      return "malformed line, expected 'name = value' or 'name = value+/-sigma'";
    case ParameterRule::malformed_number:
      return "malformed number";
    case ParameterRule::missing_field:
      return "missing name";
    case ParameterRule::repeated_field:
      return "repeated name";
    case ParameterRule::unknown_field:
      return "unknown name";
    case ParameterRule::symmetry_mismatch:
      return "value contradicts the model's symmetry";
    case ParameterRule::wrong_type:
      return "wrong JSON type";
    case ParameterRule::malformed_json:
      return "malformed JSON";
    case ParameterRule::unreadable_file:
      return "cannot read file";
    case ParameterRule::not_text:
      return "not a parameter file's text";
    case ParameterRule::unwritable_file:
      return "cannot write file";
    case ParameterRule::unknown_bicycle:
      return "unknown bicycle";
  }
  return "invalid parameter";  // unreachable: every enumerator is handled above
}

namespace {

std::string compose(const std::string& source, const std::string& field, ParameterRule rule, const std::string& detail,
                    std::optional<std::size_t> line) {
  std::string message = source;
  if (line) message.append(":").append(std::to_string(*line));
  message.append(": ");
  if (!field.empty()) message.append(field).append(": ");
  message.append(describe(rule));
  if (!detail.empty()) message.append(" (").append(detail).append(")");
  return message;
}

}  // namespace

ParameterError::ParameterError(std::string source, std::string field, ParameterRule rule, std::string detail,
                               std::optional<std::size_t> line)
    : InputError(compose(source, field, rule, detail, line)),
      source_(std::move(source)),
      field_(std::move(field)),
      rule_(rule),
      detail_(std::move(detail)),
      line_(line) {}

}  // namespace whipple
