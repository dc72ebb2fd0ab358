// The flags of `speeds` and `eigen` that propagate the parameters' uncertainties.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace whipple::app {

/// The uncertainty flags of `speeds` and `eigen`.
struct UncertaintyOptions {
  bool first_order{false};      ///< --uncertainty
  std::optional<long> samples;  ///< --samples N: Monte Carlo with N parameter sets
  std::uint64_t seed{1};        ///< --seed S
  int threads{0};               ///< --threads T; 0: one per core (the result does not depend on it)
  std::string figure;           ///< eigen --figure DIR: Figure 3 with bands
  std::string python;           ///< the Python that draws it (as for validate)

  bool requested() const { return first_order || samples.has_value(); }
};

}  // namespace whipple::app
