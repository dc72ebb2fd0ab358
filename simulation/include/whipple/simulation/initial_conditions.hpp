// Consistent initial conditions of the DAE from the user's free inputs: the
// seven coordinates other than the pitch, and the lean rate, steer rate and forward speed.
#pragma once

#include "whipple/common/error.hpp"

#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple {

/// The inputs a user chooses; everything else follows from the constraints.
struct InitialConditions {
  double x_P{};        ///< rear contact, N x [m]
  double y_P{};        ///< rear contact, N y [m]
  double psi{};        ///< yaw [rad]
  double phi{};        ///< lean [rad]
  double delta{};      ///< steer [rad]
  double theta_R{};    ///< rear wheel rotation [rad]
  double theta_F{};    ///< front wheel rotation [rad]
  double phi_dot{};    ///< lean rate [rad/s]
  double delta_dot{};  ///< steer rate [rad/s]
  double v{};          ///< forward speed -rR dtheta_R/dt [m/s] (negative: rolling backwards)
};

/// A non-finite initial condition, or rates the constraints do not determine.
class InitialConditionError : public InputError {
 public:
  using InputError::InputError;
};

/// Coordinates and rates that satisfy all constraints: Phi(q) = 0, G(q) u = 0.
struct ConsistentState {
  Vector8<double> q;  ///< coordinates, with theta_B from the pitch solve
  Vector8<double> u;  ///< all eight rates, the dependent ones from G u = 0
};

/// @throws InitialConditionError naming the first non-finite field.
void validate_initial_conditions(const InitialConditions& initial);

/// theta_B from the model's pitch solve (Phi = 0, whipple/nonlinear/pitch.hpp), then the rates of
/// x_P, y_P, psi, theta_B, theta_F from the five velocity constraints G(q) u = 0 (linear in
/// them) given phi_dot, delta_dot and theta_R_dot = -v / rR.
/// @throws InitialConditionError naming the field for a non-finite input, or when lean
///   rate, steer rate and forward speed do not determine the other rates (front wheel
///   crosswise to the line between the contacts).
/// @throws NoConfigurationError (from the pitch solve) naming lean or steer when the front
///   wheel cannot touch the ground.
ConsistentState consistent_state(const WhippleModel& model, const InitialConditions& initial);

}  // namespace whipple
