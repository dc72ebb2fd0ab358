#include "whipple/turns/steady_turn.hpp"

#include <cmath>
#include <limits>

#include "whipple/nonlinear/eom.hpp"

namespace whipple {

SteadyTurn steady_turn_state(const WhippleModel& model, double phi, double delta, double v, double T_delta) {
  SteadyTurn turn;
  turn.phi = phi;
  turn.delta = delta;
  turn.v = v;
  turn.T_delta = T_delta;
  turn.theta_R_dot = -v / model.geometry().rR;  // v = -rR dtheta_R/dt (section 5)
  EomCoordinates<double> coordinates = EomCoordinates<double>::Zero();
  coordinates[kEomPhi] = phi;
  coordinates[kEomDelta] = delta;
  const EquationsOfMotion<double> eom = equations_of_motion(
      model, coordinates, EomSpeeds<double>(0.0, 0.0, turn.theta_R_dot), GeneralizedInputs<double>{0.0, T_delta, 0.0});
  turn.theta_B = eom.theta_B;
  turn.theta_F_dot = eom.u[kThetaF];
  turn.psi_dot = eom.u[kPsi];
  // The rear contact P moves on a circle about the turn's centre at the yaw rate.
  const double speed_P = std::hypot(eom.u[kXP], eom.u[kYP]);
  turn.radius = turn.psi_dot == 0.0 ? std::numeric_limits<double>::infinity() : speed_P / std::abs(turn.psi_dot);
  turn.contact_forces = eom.contact_forces;
  turn.on_the_ground = eom.contact_forces.rear.normal >= 0.0 && eom.contact_forces.front.normal >= 0.0;
  turn.accelerations = {eom.u_dot[kPhi], eom.u_dot[kDelta], eom.u_dot[kThetaR]};
  return turn;
}

SteadyTurn steady_turn(const WhippleModel& model, double phi, double delta, double v, double T_delta,
                       DifferentiationMethod method) {
  SteadyTurn turn = steady_turn_state(model, phi, delta, v, T_delta);
  turn.stability = turn_stability(model, turn, method);
  return turn;
}

}  // namespace whipple
