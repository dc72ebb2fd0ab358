#include "whipple/turns/turn_equations.hpp"

#include <cmath>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple {
namespace {

BicycleParameters without_gravity(BicycleParameters p) {
  p.g = 0.0;
  return p;
}

/// The split of the turn's rates: phi_dot = delta_dot = 0 and dtheta_R/dt are the given ones.
const SpeedPartition kTurnRates{{kPhi, kDelta, kThetaR}, {kXP, kYP, kPsi, kThetaB, kThetaF}};

}  // namespace

TurnEquations::TurnEquations(const WhippleModel& model)
    : model_(model), weightless_(without_gravity(model.parameters())) {}

TurnCoefficients TurnEquations::at(double phi, double delta, bool with_torque,
                                   std::optional<double> pitch_guess) const {
  TurnCoefficients c;
  c.theta_B = pitch_guess ? solve_pitch_from(model_, phi, delta, *pitch_guess) : solve_pitch(model_, phi, delta);
  Vector8<double> q = Vector8<double>::Zero();
  q[kPhi] = phi;
  q[kThetaB] = c.theta_B;
  q[kDelta] = delta;
  // One tree configuration and one factorization of G's dependent block for the three, and
  // Kane's equations for the split (3 x 3, constrained_accelerations.hpp): the same
  // accelerations as the equations of motion's whole solve, to rounding.
  TreeState<double> state = tree_geometry(model_, q);
  const AllowedMotions motions(constraint_jacobian(state), kTurnRates);
  if (!motions.regular()) {
    throw NoConfigurationError(concat({"steer delta = ", format_exact(delta),
                                       " rad: the front wheel is crosswise to the line between the contacts, "
                                       "where the wheel rate does not determine the motion"}));
  }
  const auto lateral = [&](const WhippleModel& model, const Vector8<double>& u, double T_delta) {
    state.motion = tree_motion(state.pose, u);
    const std::optional<Vector8<double>> u_dot = kane_accelerations(model, state, motions, {0.0, T_delta, 0.0});
    if (!u_dot) throw singular_mass_error();
    return Eigen::Vector2d((*u_dot)[kPhi], (*u_dot)[kDelta]);
  };
  const Vector8<double> rest = Vector8<double>::Zero();
  c.gravity = lateral(model_, rest, 0.0);
  c.velocity = lateral(weightless_, motions.N().col(2), 0.0);  // dtheta_R/dt = 1: N's third column
  c.torque = with_torque ? lateral(weightless_, rest, 1.0) : Eigen::Vector2d::Zero();  // at rest, 1 N m
  return c;
}

TurnCoefficients TurnCoefficientsAlongPath::at(double phi, double delta, bool with_torque) {
  constexpr double kNear = 0.1;  // rad
  const bool near = last_theta_B_ && std::abs(phi - last_phi_) < kNear && std::abs(delta - last_delta_) < kNear;
  const std::optional<double> guess = near ? last_theta_B_ : std::nullopt;
  last_theta_B_.reset();  // a configuration that throws leaves no pitch to start from
  const TurnCoefficients c = equations_.at(phi, delta, with_torque, guess);
  last_phi_ = phi, last_delta_ = delta, last_theta_B_ = c.theta_B;
  return c;
}

bool turn_holds(const SteadyTurn& turn, const TurnEquations& equations) {
  // The turn's pitch is a root already (solved afresh by steady_turn): Newton from it stays
  // there in one step, where the solve from upright marches to it again.
  const TurnCoefficients c = equations.at(turn.phi, turn.delta, true, turn.theta_B);
  const double s = turn.theta_R_dot * turn.theta_R_dot;
  const double terms = c.gravity.norm() + c.velocity.norm() * s + c.torque.norm() * std::abs(turn.T_delta);
  constexpr double kCancellation = 1e-12;
  return turn.accelerations.head<2>().cwiseAbs().maxCoeff() <= kCancellation * terms;
}

namespace {
double cross(const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x[0] * y[1] - x[1] * y[0]; }
}  // namespace

double torque_turn_residual(const TurnCoefficients& c, double delta, double T_delta) {
  return cross(c.velocity, c.gravity + T_delta * c.torque) / std::sin(delta);
}

double turn_rear_rate_squared(const TurnCoefficients& c, double T_delta) {
  return -c.velocity.dot(c.gravity + T_delta * c.torque) / c.velocity.squaredNorm();
}

double speed_turn_residual(const TurnCoefficients& c, double rear_rate_squared) {
  return cross(c.torque, c.velocity * rear_rate_squared + c.gravity);
}

double turn_steer_torque(const TurnCoefficients& c, double rear_rate_squared) {
  return -c.torque.dot(c.velocity * rear_rate_squared + c.gravity) / c.torque.squaredNorm();
}

}  // namespace whipple
