// The typed exception for bad bicycle parameters, from any source (built-ins, text files,
// JSON, command-line specs): its message names the source, the field and the rule broken.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "whipple/common/error.hpp"

namespace whipple {

/// The rules a parameter set or parameter file can break.
enum class ParameterRule {
  not_finite,            ///< a value (or uncertainty) is NaN or infinite
  out_of_range,          ///< a number too large for a double, or nonzero below its normal range
  negative_mass,         ///< mR, mB, mH or mF < 0
  negative_radius,       ///< rR or rF < 0
  negative_inertia,      ///< a principal moment of an inertia tensor < 0
  inertia_triangle,      ///< a principal moment > the sum of the other two (Table 1 caption)
  wheel_axial_inertia,   ///< a wheel's Iyy > 2 Ixx
  steer_tilt_range,      ///< lambda outside (-pi/2, pi/2)
  wheel_base,            ///< w <= 0
  no_mass,               ///< mR + mB + mH + mF = 0
  negative_gravity,      ///< g < 0
  zero_radius_spin,      ///< a wheel with r = 0 but Iyy != 0 (S = Iyy/r undefined)
  negative_uncertainty,  ///< a standard uncertainty < 0
  malformed_line,        ///< a text line that is not `name = value[+/-sigma]`
  malformed_number,      ///< a token that is not entirely a number
  missing_field,         ///< a required name is absent
  repeated_field,        ///< a name is given twice
  unknown_field,         ///< a name that is not a parameter
  symmetry_mismatch,     ///< IRzz/IFzz differ from the wheel's Ixx, or yB/yH differ from 0
  wrong_type,            ///< a JSON value of the wrong type
  malformed_json,        ///< JSON syntax error
  unreadable_file,       ///< a file that cannot be opened or read
  not_text,              ///< input that is empty, too large for a parameter file, or not UTF-8
  unwritable_file,       ///< a file that cannot be written
  unknown_bicycle,       ///< a bicycle spec that is neither a built-in name nor a .json/.txt path
};

/// The rule as a sentence, as it appears in messages.
std::string_view describe(ParameterRule rule);

/// Bad parameter input. what() is "<source>[:<line>]: [<field>: ]<rule>[ (<detail>)]".
class ParameterError : public InputError {
 public:
  /// @param source where the parameters came from (file path, "benchmark", ...)
  /// @param field  the field(s) concerned as named in files, or "" if none applies
  /// @param rule   the rule broken
  /// @param detail the offending values, or a hint; may be empty
  /// @param line   1-based line in the source, if known
  ParameterError(std::string source, std::string field, ParameterRule rule, std::string detail = {},
                 std::optional<std::size_t> line = std::nullopt);

  const std::string& source() const { return source_; }      ///< where the input came from
  const std::string& field() const { return field_; }        ///< field(s) concerned, or ""
  ParameterRule rule() const { return rule_; }               ///< the rule broken
  const std::string& detail() const { return detail_; }      ///< the offending values or hint, or ""
  std::optional<std::size_t> line() const { return line_; }  ///< 1-based line, if known

 private:
  std::string source_;
  std::string field_;
  ParameterRule rule_;
  std::string detail_;
  std::optional<std::size_t> line_;
};

}  // namespace whipple
