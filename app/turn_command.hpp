// `whipple turn`: the steady turns of the nonlinear Whipple bicycle that match two given
// quantities among lean, steer, speed and steer torque (whipple/turns/turn_search.hpp), each
// with its rates, radius, contact forces and the eigenvalues of the linearization about it;
// with --animation FILE.html, the run of `simulate` started on one of them as its animation
// page (turn_animation.hpp).
#pragma once

#include <optional>
#include <string>

#include "cli_options.hpp"      // CommandOutput
#include "linear_commands.hpp"  // OutputFormat
#include "simulate_command.hpp"
#include "whipple/nonlinear/linearization.hpp"
#include "whipple/turns/speed_held_stability.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct TurnOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  std::optional<double> lean;            ///< phi [rad]
  std::optional<double> steer;           ///< delta [rad]
  std::optional<double> speed;           ///< v [m/s]
  std::optional<double> steer_torque;    ///< T_delta [N m]
  /// How the linearization about each turn is differentiated (its eigenvalues, "stable").
  DifferentiationMethod method{DifferentiationMethod::automatic};
  /// --held: the quantity the rider holds while each turn's stability is judged.
  HeldQuantity held{HeldQuantity::steer_torque};
  OutputFormat format{OutputFormat::text};
  /// --animation FILE.html: the page of `simulate` started on a turn found (turn_animation.hpp);
  /// none if empty.
  std::string animation;
  double duration = SimulateOptions{}.duration;  ///< --duration: the run's length [s]
  std::optional<long> turn;                      ///< --turn N (1-based): the turn it starts on
};

/// "ad" or "fd". @throws UsageError naming the option otherwise.
DifferentiationMethod parse_turn_method(const std::string& text);

/// --held of `command`: "torque" or "speed". @throws UsageError for anything else.
HeldQuantity parse_held_quantity(const std::string& command, const std::string& text);

/// The turns, or the reason there is none (not an error: exit status 0); with --animation the
/// page written and the run's status (kSimulationFailedStatus when the integrator failed).
/// @throws ParameterError for a bicycle that cannot be loaded; NonlinearModelError naming a
///   bicycle the nonlinear model cannot represent; UsageError "turn --OPTION: ..." for a
///   request the search refuses (not two given, neither angle, lean or steer out of range)
///   and for given angles that put the front wheel off the ground; as animate_turn.
CommandOutput turn_command(const TurnOptions& options);

/// `whipple turn` registered on `app`, its options read into a TurnOptions; its callback
/// leaves turn_command's run in `chosen`.
void add_turn_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
