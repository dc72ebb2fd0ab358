// `whipple eom`: the nonlinear equations of motion at one state, exact to round-off
// (no integration): the solved pitch, all eight rates and accelerations, the contact forces.
#pragma once

#include <string>

#include "linear_commands.hpp"  // OutputFormat

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct EomOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  std::string coordinates;               ///< "x_P,y_P,psi,phi,delta,theta_R,theta_F" [m, m, rad...]
  std::string speeds;                    ///< "phi_dot,delta_dot,theta_R_dot" [rad/s]
  OutputFormat format{OutputFormat::text};
};

/// @throws ParameterError for a bicycle that cannot be loaded; UsageError for a list of the
///   wrong length or a non-finite value; NonlinearModelError for a bicycle the nonlinear model
///   cannot represent (zero wheel radius, a mass matrix singular on the allowed motions);
///   NoConfigurationError where the front wheel cannot
///   touch the ground. Each message names its source (the bicycle, or the option).
std::string eom_command(const EomOptions& options);

/// `whipple eom` registered on `app`, its options read into an EomOptions; its callback
/// leaves eom_command's run in `chosen`.
void add_eom_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
