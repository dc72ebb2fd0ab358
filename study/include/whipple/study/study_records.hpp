// What a study stores: one row per run of the grid or random sample, one row per speed of
// the boundary search (docs/studies.md, "Outcomes" and "The boundary").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "whipple/simulation/initial_conditions.hpp"

namespace whipple::study {

/// What became of a run, by the rules of docs/studies.md ("Outcomes"): its fate, decided as
/// it went (fate.hpp), or the event that ended it.
enum class Outcome {
  recovered,      ///< near upright straight running, every mode of the linear model decays
  capsizes,       ///< near upright, a real root of the linear model is unstable
  weave_grows,    ///< near upright, the weave pair alone is unstable
  bounded_weave,  ///< a weave settled on a periodic orbit
  steady_turn,    ///< lean and steer rates that stay tiny and keep falling
  undecided,      ///< none of the above by the maximum duration
  fell,           ///< |phi| passed the fall limit
  lifted,         ///< a wheel's normal force turned negative
  failed,         ///< the integrator stopped (message)
  /// The start is not one the model can hold (no configuration at that lean and steer, the
  /// dependent rates undetermined, or a wheel's normal force negative at t = 0); message says why.
  refused,
};

/// How many outcomes there are (refused is the last).
inline constexpr std::size_t kOutcomeCount = static_cast<std::size_t>(Outcome::refused) + 1;

/// "recovered", "capsizes", "weave_grows", "bounded_weave", "steady_turn", "undecided", "fell",
/// "lifted", "failed", "refused".
const char* to_string(Outcome outcome);

/// The outcome named `text`, or nullopt.
std::optional<Outcome> outcome_from_string(const std::string& text);

/// The start quantities a study can vary, by their names in descriptions and databases.
enum class StartQuantity { speed, lean, steer, lean_rate, steer_rate, yaw };

/// Every start quantity, in the order of the enumeration.
inline constexpr StartQuantity kStartQuantities[] = {StartQuantity::speed,      StartQuantity::lean,
                                                     StartQuantity::steer,      StartQuantity::lean_rate,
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
  long run = 0;             ///< index of the run in the study, 0 ... run_count - 1
  std::string hash;         ///< 16 hex digits of (bicycle, start, tolerances, rules, version)
  std::string bicycle;      ///< the bicycle's name in the study
  InitialConditions start;  ///< the start (speed v, lean phi, steer delta, their rates, yaw psi)
  Outcome outcome = Outcome::failed;
  std::string message;  ///< what ended the run (the simulator's message)
  double end_time{};    ///< time of the last sample [s]
  /// Forward speed at the last sample; for a recovered run the speed of upright straight
  /// running with the run's energy, which it tends to [m/s].
  double final_speed{};
  double final_lean{};    ///< phi at the last sample [rad]
  double final_steer{};   ///< delta at the last sample [rad]
  double max_abs_lean{};  ///< largest |phi| of the samples [rad]
  /// recovered, capsizes, weave_grows, bounded_weave, steady_turn: when it was decided (the
  /// run's end) [s].
  std::optional<double> decided_time;
  std::optional<double> fall_time;  ///< fell, lifted: the event's time [s]
  double energy_drift{};            ///< max |E - E(0)| / |E(0)| over the samples
  double holonomic_residual{};      ///< max |Phi| of the samples [m]
  double nonholonomic_residual{};   ///< max contact-velocity residual of the samples [m/s]
  long steps{};                     ///< integrator steps
  double cpu_seconds{};             ///< processor time of the run [s]; differs between repetitions
};

/// Where the outcome of a pushed run changes between recovered and not: two pushes closer
/// than the search's tolerance.
struct BoundaryEdge {
  double low{}, high{};                                               ///< the pushes [unit of push], low < high
  Outcome at_low = Outcome::recovered, at_high = Outcome::recovered;  ///< one of them recovered
};

/// The recoverable push at one speed of one bicycle: the pushes in [0, max] scanned, and
/// each change between recovered and not bisected to an edge.
struct BoundaryRecord {
  long task = 0;        ///< index among the (bicycle, speed) pairs, bicycle slowest
  std::string hash;     ///< 16 hex digits of (bicycle, speed, push, search, tolerances, rules, version)
  std::string bicycle;  ///< the bicycle's name in the study
  double speed{};       ///< forward speed [m/s]
  StartQuantity push = StartQuantity::lean_rate;  ///< the quantity pushed
  /// The largest push found to recover [unit of push]; nullopt when none does.
  std::optional<double> recovers;
  /// The smallest push above `recovers` found not to (its edge's high end); nullopt when the
  /// search's maximum recovers or none does.
  std::optional<double> does_not_recover;
  /// The outcome at does_not_recover; nullopt with it.
  std::optional<Outcome> outcome_above;
  /// Every edge found, in increasing push: more than one where the recovering pushes are
  /// not an interval.
  std::vector<BoundaryEdge> edges;
  /// The search at twice the maximum duration found the same edges to the tolerance (or no
  /// run of the search was undecided, so that a longer one would make the same runs).
  bool converged = false;
  /// The largest push for which the linear model (5.3) at this speed predicts the lean of the
  /// first 5 s of the run to within 10 % of its own largest lean; nullopt: not even the
  /// smallest push tried (the tolerance).
  std::optional<double> linear_push;
  long runs{};           ///< simulations the search took, both durations and linear_push's
  double cpu_seconds{};  ///< processor time of the search [s]; differs between repetitions
};

}  // namespace whipple::study
