// The steady-motion Jacobian at a turn's state, which both held quantities' linearizations
// start from (turn_stability.cpp, speed_held_stability.cpp).
#pragma once

#include <Eigen/Core>

#include "whipple/nonlinear/linearization.hpp"
#include "whipple/turns/steady_turn.hpp"

namespace whipple {

/// d(phi'', delta'', theta_R'') / d(kSteadyMotionVariables) at the turn's lean, steer, rear
/// wheel rate and steer torque (phi_dot = delta_dot = 0), by `method`.
Eigen::Matrix<double, 3, 6> turn_jacobian(const WhippleModel& model, const SteadyTurn& turn,
                                          DifferentiationMethod method);

/// The torque-held A of TurnStability (steady_turn.hpp) from the turn's Jacobian J: the
/// rates of the coordinates, then J's columns of the state, in its order.
Eigen::Matrix<double, 5, 5> torque_held_matrix(const Eigen::Matrix<double, 3, 6>& J);

}  // namespace whipple
