// `whipple turns`: the families of steady turns, either hands-free (steer torque 0, each turn
// with the speed it needs) or at one speed (each turn with the steer torque it needs), traced
// by continuation over lean in (-pi/2, pi/2) and steer in (-pi, pi].
//
// Both are the zero curves of one scalar function of (phi, delta) (turn_search.hpp): with the
// torque 0, cross(a, b) / sin(delta) (a s + b = 0 has a solution s; turns need s >= 0); at a
// speed, cross(c, a s + b). Seeds are the sign changes of the function along the lines of a
// grid over the whole range; from each, a secant predictor of one step along the curve and a
// corrector by Brent's method on the line normal to it (linear/brent.hpp) trace the curve both
// ways until it leaves the range, closes on itself or enters a region with no configuration.
// A seed near a traced point lies on a curve already traced.
#pragma once

#include <optional>
#include <vector>

#include "whipple/turns/steady_turn.hpp"

namespace whipple {

struct FamilyOptions {
  /// Turns at this forward speed [m/s] with the torque each needs; hands-free turns (steer
  /// torque 0) with the speed each needs when empty.
  std::optional<double> speed;
  double step = 0.01;       ///< distance between the points of a curve in the (phi, delta) plane [rad]
  double max_speed = 20.0;  ///< hands-free turns faster than this are left out [m/s]
  int lean_lines = 90;      ///< seed grid: lines of constant lean over (-pi/2, pi/2)
  int steer_lines = 180;    ///< seed grid: lines of constant steer over (-pi, pi]

  /// @throws TurnRequestError (turn_search.hpp) naming the field: speed not finite, step not
  ///   in [0.001, 0.04], max_speed not positive, grid lines fewer than 8 or more than 10000.
  void validate() const;
};

/// One family: the turns along one piece of a curve, in order, where every point is a turn
/// (hands-free: s >= 0 and v <= max_speed), each with its stability.
struct TurnFamily {
  std::vector<SteadyTurn> turns;
};

/// Every family the seed grid finds.
std::vector<TurnFamily> trace_turn_families(const WhippleModel& model, const FamilyOptions& options);

}  // namespace whipple
