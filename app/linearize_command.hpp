// `whipple linearize`: the numerical linearization of the nonlinear model about upright
// straight running, M, C1, K0, K2 recovered from it, and their agreement with
// Appendix A in digits.
#pragma once

#include <string>
#include <vector>

#include "linear_commands.hpp"  // OutputFormat

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

/// Which differentiation the command runs.
enum class LinearizeMethod { fd, ad, both };

struct LinearizeOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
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

/// `whipple linearize` registered on `app`, its options read into a LinearizeOptions; its
/// callback leaves linearize_command's run in `chosen`.
void add_linearize_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
