// The nonlinear model's results as JSON documents (`whipple eom`, `simulate`, `linearize`,
// `turn` with --json; the Python module's dictionaries).
#pragma once

#include <complex>
#include <span>
#include <string>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/eom.hpp"
#include "whipple/output/json_text.hpp"
#include "whipple/simulation/simulation.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/turn_search.hpp"
#include "whipple/validation/linearization_check.hpp"

namespace whipple::output {

/// {"re": ..., "im": ...}
Json complex_json(std::complex<double> z);

/// {"rear": {"longitudinal", "lateral", "normal"}, "front": {...}} [N]
Json contact_forces_json(const ContactForces<double>& forces);

/// {"theta_B", "rates": {x_P ... theta_F}, "accelerations": {...}, "contact_forces"}
Json eom_json(const EquationsOfMotion<double>& eom);

/// One sample: t, the coordinates and their rates by name (x_P_dot, ...), v, phi_ddot,
/// delta_ddot, "inputs", "contact_forces", "energy", "residuals".
Json sample_json(const TrajectorySample& sample);

/// The summary of a run of `bicycle`: status, message, integrator, t_end, steps, the initial
/// and final samples, energy, the residuals' maxima, cpu_seconds.
Json simulation_json(const std::string& bicycle, const SimulationSummary& summary);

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
