// `whipple modes`: the mode shapes of the linearized equations (5.3) at one speed or over a
// range: each eigenvector's (phi, delta) scaled to lean phi = 1, the steer's magnitude and
// phase relative to the lean, as text, JSON or CSV, and as a phasor figure (--figure).
#pragma once

#include <string>
#include <vector>

#include "linear_commands.hpp"  // OutputFormat

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct ModesOptions {
  std::string bicycle{"benchmark"};     ///< built-in name or parameter file path
  bool accept_measured_inertia{false};  ///< ValidationOptions::accept_measured_inertia
  std::vector<double> speeds;           ///< forward speeds v [m/s], in order
  OutputFormat format{OutputFormat::text};
  std::string figure;  ///< --figure DIR: the phasors at each speed (one speed)
  std::string python;  ///< the Python that draws it
};

/// @throws ParameterError for a bicycle that cannot be loaded; ComputationError as
///   mode_shapes; OutputError when the figure cannot be drawn.
std::string modes_command(const ModesOptions& options);

/// `whipple modes` registered on `app`; its callback leaves its work in `chosen`.
void add_modes_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
