// `whipple bode`: the transfer function of the linearized equations (5.3) from one applied
// torque to lean or steer (or their rates) at one or several speeds: its polynomials in s,
// zeros and poles, and its frequency response (magnitude in dB, unwrapped phase in degrees),
// as text, JSON or CSV, and as a Bode diagram (--figure).
#pragma once

#include <string>
#include <vector>

#include "linear_commands.hpp"  // OutputFormat
#include "whipple/linear/transfer_function.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct BodeOptions {
  std::string bicycle{"benchmark"};     ///< built-in name or parameter file path
  bool accept_measured_inertia{false};  ///< ValidationOptions::accept_measured_inertia
  std::vector<double> speeds;           ///< forward speeds v [m/s], in the order given
  TorqueInput input{TorqueInput::T_delta};
  ResponseOutput output{ResponseOutput::phi};
  std::vector<double> frequencies;  ///< omega [rad/s], increasing and positive
  OutputFormat format{OutputFormat::text};
  std::string figure;  ///< --figure DIR: the Bode diagram
  std::string python;  ///< the Python that draws it
};

/// "A:B:N" -> N frequencies log-spaced from A to B (both kept exactly), 0 < A < B, 2 <= N <=
/// 1,000,000. @throws UsageError naming --frequencies and the rule broken.
std::vector<double> parse_frequency_range(const std::string& text);

/// @throws ParameterError for a bicycle that cannot be loaded; OutputError when the figure
///   cannot be drawn.
std::string bode_command(const BodeOptions& options);

/// `whipple bode` registered on `app`; its callback leaves its work in `chosen`.
void add_bode_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
