// The nonlinear model's results as JSON documents (`whipple eom`, `linearize`, `turn` with
// --json; the Python module's dictionaries); those of a run are simulation_json.hpp's.
#pragma once

#include <complex>
#include <span>
#include <string>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/eom.hpp"
#include "whipple/output/json_text.hpp"
#include "whipple/output/simulation_json.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/turn_search.hpp"
#include "whipple/validation/linearization_check.hpp"

namespace whipple::output {

/// {"theta_B", "rates": {x_P ... theta_F}, "accelerations": {...}, "contact_forces"}
Json eom_json(const EquationsOfMotion<double>& eom);

/// One numerical linearization against Appendix A: its fitted M, C1, K0, K2, "A" and "B" at
/// each speed, the digits agreeing, the fit's residual and the largest coupling to the
/// ignorable coordinates.
Json linearization_json(const validation::LinearizationCheck& check);

/// One turn: its angles and rates, radius (null for straight running), T_delta, contact
/// forces, residual accelerations, family eigenvalue, eigenvalues, stable, on_the_ground; with
/// `speed_held`, the eigenvalues and stability with the speed held, its T_thetaR, and no family
/// eigenvalue (speed_held_stability.hpp).
Json turn_json(const SteadyTurn& turn, const SpeedHeldStability* speed_held = nullptr);

/// A search's answer: {"bicycle", "method": "ad" | "fd", "held": "torque" | "speed", "given",
/// "turns", "no_turn_reason"}, `given` the request's quantities by their keys in a turn (phi,
/// delta, v, T_delta); the speed held when `speed_held` has one entry per turn.
Json turn_search_json(const std::string& bicycle, DifferentiationMethod method, const TurnRequest& request,
                      const TurnSearch& search, std::span<const SpeedHeldStability> speed_held = {});

}  // namespace whipple::output
