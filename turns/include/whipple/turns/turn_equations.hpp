// The equations of a steady turn: a motion of the nonlinear Whipple bicycle with constant
// lean phi, steer delta, pitch theta_B and wheel rates (Basu-Mandal, Chatterjee and
// Papadopoulos, "Hands-free circular motions of a benchmark bicycle", Proc. R. Soc. A 463
// (2007), section 3). At a configuration (phi, delta) with phi_dot = delta_dot = 0 every rate
// is proportional to the rear wheel rate dtheta_R/dt (G u = 0 is linear), the velocity terms
// of the Newton-Euler equations are quadratic in the rates, gravity does not depend on them
// and the steer torque enters linearly, so the lean and steer accelerations are exactly
//   (phi'', delta'') = a(phi, delta) s + b(phi, delta) + c(phi, delta) T_delta,  s = (dtheta_R/dt)^2,
// and a steady turn is a zero of this 2-vector. (theta_R'' then vanishes too: the energy is
// conserved and the kinetic energy is proportional to s.) Evaluated from the model's own
// equations of motion (nonlinear/eom.hpp), nothing linearized.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "whipple/nonlinear/model.hpp"
#include "whipple/turns/steady_turn.hpp"

namespace whipple {

/// The coefficients a, b, c at one configuration; each a 2-vector (lean, steer).
struct TurnCoefficients {
  Eigen::Vector2d velocity;  ///< a: (phi'', delta'') per (dtheta_R/dt)^2 [1]
  Eigen::Vector2d gravity;   ///< b: (phi'', delta'') at rest without torque [1/s^2]
  Eigen::Vector2d torque;    ///< c: (phi'', delta'') per unit steer torque [1/(kg m^2)]
  double theta_B{};          ///< the pitch at (phi, delta) [rad]
};

/// The coefficients of one bicycle. Each is evaluated alone, without a difference of two
/// evaluations that would leave rounding where it is small (a vanishes on straight running,
/// delta = 0): b by the bicycle at rest, a and c by the same bicycle without gravity (g = 0).
class TurnEquations {
 public:
  explicit TurnEquations(const WhippleModel& model);

  const WhippleModel& model() const { return model_; }

  /// a, b and c at lean phi and steer delta [rad]; c left zero unless `with_torque`. The
  /// pitch by Newton's method from `pitch_guess` (a nearby configuration's, so that the
  /// root stays on its branch: solve_pitch_from of pitch.hpp) when given, else from upright.
  /// @throws NoConfigurationError where no pitch puts the front wheel on the ground, or the
  ///   wheel rates do not determine the motion (nonlinear/eom.hpp).
  TurnCoefficients at(double phi, double delta, bool with_torque = true,
                      std::optional<double> pitch_guess = std::nullopt) const;

 private:
  WhippleModel model_;
  WhippleModel weightless_;  ///< the same bicycle with g = 0
};

/// The coefficients along a path of nearby configurations (a scan, a traced curve): each
/// pitch by Newton's method from the last one evaluated when that is within 0.1 rad in lean
/// and steer (the pitch's roots lie about pi apart), else from upright.
class TurnCoefficientsAlongPath {
 public:
  explicit TurnCoefficientsAlongPath(const TurnEquations& equations) : equations_(equations) {}
  const TurnEquations& equations() const { return equations_; }
  TurnCoefficients at(double phi, double delta, bool with_torque);

 private:
  const TurnEquations& equations_;
  double last_phi_{}, last_delta_{};
  std::optional<double> last_theta_B_;
};

/// Whether a turn found from the coefficients satisfies the equations of motion, which it
/// does to the rounding of the terms that cancel in them: gravity's, the velocity terms' and
/// the torque's, each of up to |b|, |a| s and |c T| (1e-12 of them; true zeros measure below
/// 1e-13 of them). A sign change of the scalars below across a jump (the pitch changing
/// branch), or coefficients that have lost their digits (a steer within rounding of straight
/// running), give a point that does not.
bool turn_holds(const SteadyTurn& turn, const TurnEquations& equations);

/// At a given steer torque T: a s + (b + c T) = 0 has a solution s iff a and b + c T are
/// parallel, so the turns are the zeros of cross(a, b + c T), divided by sin(delta) because a
/// vanishes on straight running (delta = 0 or pi), where the zero is no turn.
double torque_turn_residual(const TurnCoefficients& c, double delta, double T_delta);

/// s = (dtheta_R/dt)^2 at a zero of torque_turn_residual: a turn where s >= 0.
double turn_rear_rate_squared(const TurnCoefficients& c, double T_delta);

/// At a given s = (dtheta_R/dt)^2: a s + b + c T = 0 has a solution T iff a s + b is
/// parallel to c, so the turns are the zeros of cross(c, a s + b).
double speed_turn_residual(const TurnCoefficients& c, double rear_rate_squared);

/// T at a zero of speed_turn_residual [N m].
double turn_steer_torque(const TurnCoefficients& c, double rear_rate_squared);

}  // namespace whipple
