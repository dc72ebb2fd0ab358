// `whipple linearize`: the numerical linearization of the nonlinear model about upright
// straight running, M, C1, K0, K2 recovered from it, and their agreement with
// Appendix A in digits.
#pragma once

#include <string>
#include <vector>

#include "linear_commands.hpp"  // OutputFormat

namespace whipple::app {

/// Which differentiation the command runs.
enum class LinearizeMethod { fd, ad, both };

struct LinearizeOptions {
  std::string bicycle{"benchmark"};  ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  /// Forward speeds v [m/s]: those of Table 2 by default, which separate K0, K2 and C1.
  std::vector<double> speeds{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  LinearizeMethod method{LinearizeMethod::both};
  OutputFormat format{OutputFormat::text};
};

/// "fd", "ad" or "both". @throws UsageError naming the option otherwise.
LinearizeMethod parse_linearize_method(const std::string& text);

/// @throws ParameterError for a bicycle that cannot be loaded; UsageError if no speed is
///   nonzero (C1 and K2 cannot be separated then) or for a bicycle the nonlinear model
///   cannot represent (zero wheel radius), naming it.
std::string linearize_command(const LinearizeOptions& options);

}  // namespace whipple::app
