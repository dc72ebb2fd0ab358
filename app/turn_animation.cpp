#include "turn_animation.hpp"

#include "usage_error.hpp"
#include "whipple/common/concat.hpp"

namespace whipple::app {
namespace {

const SteadyTurn& chosen_turn(const TurnSearch& search, const std::optional<long>& turn) {
  const std::size_t count = search.turns.size();
  if (count == 0) throw UsageError(concat({"turn --animation: no steady turn to start from: ", search.no_turn_reason}));
  const std::string range = concat({"1..", std::to_string(count)});
  if (!turn && count > 1)
    throw UsageError(concat({"turn --animation: ", std::to_string(count),
                             " steady turns found: choose the one to start from with --turn ", range}));
  const long n = turn.value_or(1);
  if (n < 1 || static_cast<std::size_t>(n) > count)
    throw UsageError(
        concat({"turn --turn: ", std::to_string(n), " is not one of the steady turns found (", range, ")"}));
  const SteadyTurn& chosen = search.turns[static_cast<std::size_t>(n) - 1];
  // A wheel's normal force negative at the start: simulate refuses it (steady_turn.hpp).
  if (!chosen.on_the_ground)
    throw UsageError(concat({"turn --animation: steady turn ", std::to_string(n),
                             " is not on the ground (a wheel's normal force is negative): no run starts from it"}));
  return chosen;
}

}  // namespace

SimulateResult animate_turn(const TurnOptions& options, const TurnSearch& search) {
  const SteadyTurn& turn = chosen_turn(search, options.turn);
  SimulateOptions simulate;
  simulate.bicycle = options.bicycle;
  simulate.accept_measured_inertia = options.accept_measured_inertia;
  simulate.speed = turn.v;
  simulate.lean = turn.phi;
  simulate.steer = turn.delta;
  simulate.lean_rate = 0.0;
  simulate.steer_rate = 0.0;
  simulate.duration = options.duration;
  simulate.steer_torque = turn.T_delta;
  simulate.animation = options.animation;
  return simulate_command(simulate);
}

}  // namespace whipple::app
