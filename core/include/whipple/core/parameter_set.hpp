// A named bicycle: its parameter values and, where the source gives them, their standard
// uncertainties (measured bicycles give one per field; nothing propagates them yet).
#pragma once

#include <array>
#include <optional>
#include <string>

#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameters.hpp"

namespace whipple {

/// Standard uncertainty per field, indexed like kParameterFields; std::nullopt where the
/// source gives none (e.g. Balanceassistv1's g, the two-mass skate). Access by member:
/// `set.uncertainty(&BicycleParameters::IBxx)`.
using ParameterUncertainties = std::array<std::optional<double>, kParameterCount>;

struct ParameterSet {
  std::string name;                      ///< bicycle name (built-in name or file stem)
  BicycleParameters values;              ///< the parameter values, SI units
  ParameterUncertainties uncertainties;  ///< standard uncertainty per field, same units

  /// The standard uncertainty of `member`, or std::nullopt if none is known.
  std::optional<double> uncertainty(double BicycleParameters::*member) const {
    return uncertainties[field_index(member)];
  }
  /// Sets (or with std::nullopt clears) the standard uncertainty of `member`.
  void set_uncertainty(double BicycleParameters::*member, std::optional<double> sigma) {
    uncertainties[field_index(member)] = sigma;
  }

  bool operator==(const ParameterSet&) const = default;
};

}  // namespace whipple
