// The part of reading parameters that does not depend on the file format: names checked
// against the field table (unknown, repeated, missing), the keys BicycleParameters writes
// that this model fixes by symmetry, and the final validation. The text and JSON readers
// feed it name/value pairs.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

class ParameterCollector {
 public:
  /// @param source names the input in error messages
  /// @param options what the final validation waives
  explicit ParameterCollector(std::string source, const ValidationOptions& options = {});

  /// Records `name = value[+/-sigma]`, given on `line` if the format has lines.
  /// @throws ParameterError for an unknown name (suggesting the nearest) or a repeated one
  void add(std::string_view name, double value, std::optional<double> sigma, std::optional<std::size_t> line);

  /// The complete, validated set named `name`.
  /// @throws ParameterError for a missing field, a symmetry key that disagrees with the
  ///         model, or any rule of validate() not waived by the options
  ParameterSet finish(std::string name) const;

  /// Every name a file may use: the 26 fields, then the symmetry keys.
  static std::vector<std::string_view> accepted_names();

  /// "did you mean 'X'?" for an unknown `name`, X the nearest of `candidates`.
  static std::string suggestion(std::string_view name, const std::vector<std::string_view>& candidates);

 private:
  struct Symmetric {
    double value;
    std::optional<std::size_t> line;
  };
  std::string source_;
  ValidationOptions options_;
  ParameterSet set_;
  std::array<bool, kParameterCount> given_{};
  std::array<std::optional<std::size_t>, kParameterCount> line_{};
  std::vector<std::pair<std::string_view, Symmetric>> symmetric_;  // in order of appearance
};

}  // namespace whipple
