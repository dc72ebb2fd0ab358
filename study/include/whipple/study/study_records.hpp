// What a study stores: one row per run of the grid or random sample, one row per speed of
// the boundary search (docs/studies.md, "Outcomes" and "The boundary").
#pragma once

#include <optional>
#include <string>

#include "whipple/nonlinear/initial_conditions.hpp"

namespace whipple::study {

/// How a run ended, by the rules of docs/studies.md ("Outcomes").
enum class Outcome {
  upright,  ///< lean, steer and their rates below the thresholds from the settling time to the end
  turning,  ///< the rates below their thresholds to the end, lean or steer not: a steady turn
  weaving,  ///< completed, neither of the above: an oscillation still present at the end
  fell,     ///< |phi| passed the fall limit
  lifted,   ///< a wheel's normal force turned negative
  failed,   ///< the integrator stopped (message)
  /// The start is not one the model can hold (no configuration at that lean and steer, the
  /// dependent rates undetermined, or a wheel's normal force negative at t = 0); message says why.
  refused,
};

/// "upright", "turning", "weaving", "fell", "lifted", "failed", "refused".
const char* to_string(Outcome outcome);

/// The outcome named `text`, or nullopt.
std::optional<Outcome> outcome_from_string(const std::string& text);

/// The start quantities a study can vary, by their names in descriptions and databases.
enum class StartQuantity { speed, lean, steer, lean_rate, steer_rate, yaw };

/// Every start quantity, in the order of the enumeration.
inline constexpr StartQuantity kStartQuantities[] = {StartQuantity::speed,     StartQuantity::lean,
                                                     StartQuantity::steer,     StartQuantity::lean_rate,
                                                     StartQuantity::steer_rate, StartQuantity::yaw};

/// "speed", "lean", "steer", "lean_rate", "steer_rate", "yaw".
const char* to_string(StartQuantity quantity);

/// The quantity named `text`, or nullopt.
std::optional<StartQuantity> start_quantity_from_string(const std::string& text);

/// The unit of a quantity: "m/s", "rad" or "rad/s".
const char* unit_of(StartQuantity quantity);

/// The value of `quantity` in `start` (speed is InitialConditions::v, yaw is psi).
double& value_of(InitialConditions& start, StartQuantity quantity);
double value_of(const InitialConditions& start, StartQuantity quantity);

/// One run of a study and what came of it. Every field but cpu_seconds is a function of the
/// study description and the run's index alone (the same bits for any number of workers).
struct RunRecord {
  long run = 0;           ///< index of the run in the study, 0 ... run_count - 1
  std::string hash;       ///< 16 hex digits of (bicycle, start, tolerances, rules, version)
  std::string bicycle;    ///< the bicycle's name in the study
  InitialConditions start;  ///< the start (speed v, lean phi, steer delta, their rates, yaw psi)
  Outcome outcome = Outcome::failed;
  std::string message;    ///< what ended the run (the simulator's message)
  double end_time{};      ///< time of the last sample [s]
  double final_speed{};   ///< forward speed at the last sample [m/s]
  double final_lean{};    ///< phi at the last sample [rad]
  double final_steer{};   ///< delta at the last sample [rad]
  double max_abs_lean{};  ///< largest |phi| of the samples [rad]
  std::optional<double> settling_time;  ///< upright, turning: from when the thresholds held [s]
  std::optional<double> fall_time;      ///< fell, lifted: the event's time [s]
  double energy_drift{};           ///< max |E - E(0)| / |E(0)| over the samples
  double holonomic_residual{};     ///< max |Phi| of the samples [m]
  double nonholonomic_residual{};  ///< max contact-velocity residual of the samples [m/s]
  long steps{};                    ///< integrator steps
  double cpu_seconds{};            ///< processor time of the run [s]; differs between repetitions
};

/// The recoverable push at one speed of one bicycle: bisection on the push between a value
/// that comes back upright and one that does not.
struct BoundaryRecord {
  long task = 0;          ///< index among the (bicycle, speed) pairs, bicycle slowest
  std::string hash;       ///< 16 hex digits of (bicycle, speed, push, search, tolerances, rules, version)
  std::string bicycle;    ///< the bicycle's name in the study
  double speed{};         ///< forward speed [m/s]
  StartQuantity push = StartQuantity::lean_rate;  ///< the quantity pushed
  /// The largest push found to come back upright [unit of push]; nullopt when not even the
  /// start without a push does.
  std::optional<double> recovers;
  /// The smallest push found not to come back upright; nullopt when the search's maximum
  /// itself recovers.
  std::optional<double> does_not_recover;
  /// The outcome at does_not_recover (fell, lifted, turning, weaving, failed); nullopt with it.
  std::optional<Outcome> outcome_above;
  long runs{};            ///< simulations the search took
  double cpu_seconds{};   ///< processor time of the search [s]; differs between repetitions
};

}  // namespace whipple::study
