// `whipple turns`: the families of steady turns of the nonlinear Whipple bicycle, hands-free
// (steer torque 0) or at one forward speed, traced by continuation
// (whipple/turns/turn_families.hpp): a summary of each family and of its stable parts, with
// every point in a CSV file and two figures on request.
#pragma once

#include <optional>
#include <string>

#include "whipple/turns/speed_held_stability.hpp"

#include "linear_commands.hpp"  // OutputFormat

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct TurnsOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  bool hands_free = false;               ///< the turns without steer torque, each at the speed it needs
  /// --speed: V, the turns at this speed [m/s], each with the torque it needs; with
  /// --stability-map, A:B:S, the map's speeds.
  std::optional<std::string> speed;
  bool stability_map = false;                     ///< --stability-map: where the turns continuing upright are stable
  HeldQuantity held{HeldQuantity::steer_torque};  ///< --held, of the map
  std::optional<std::string> lean;                ///< --lean A:B:S, the map's leans [rad]
  std::optional<double> step;                     ///< between a family's points [rad] (library default if unset)
  std::optional<double> max_speed;  ///< hands-free turns above it left out [m/s] (library default if unset)
  std::string csv;                  ///< file for every point; none if empty
  std::string figures;              ///< folder for the figures and their data; none if empty
  std::string python;               ///< the Python that draws them (find_python when empty)
  OutputFormat format{OutputFormat::text};
};

/// The summary; writes the CSV and the figures when asked.
/// @throws ParameterError for a bicycle that cannot be loaded; NonlinearModelError naming a
///   bicycle the nonlinear model cannot represent; UsageError "turns --OPTION: ..." for
///   neither or both of hands_free and speed, --max-speed with a speed, or an option the
///   tracing refuses (FamilyOptions::validate); OutputError when a file cannot be written or
///   the figures cannot be drawn.
std::string turns_command(const TurnsOptions& options);

/// `whipple turns` registered on `app`, its options read into a TurnsOptions; its callback
/// leaves turns_command's run in `chosen`.
void add_turns_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
