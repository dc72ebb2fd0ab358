#include "whipple/nonlinear/eom.hpp"

#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple {

template <class T>
EquationsOfMotion<T> equations_of_motion(const WhippleModel& model, const EomCoordinates<T>& coordinates,
                                         const EomSpeeds<T>& speeds, const GeneralizedInputs<T>& tau) {
  Vector8<T> q;
  for (int i = 0; i < 7; ++i) q[kFreeCoordinates[i]] = coordinates[i];
  q[kThetaB] = solve_pitch(model, coordinates[kEomPhi], coordinates[kEomDelta]);
  return equations_of_motion_on_constraint(model, q, speeds, tau);
}

template <class T>
EquationsOfMotion<T> equations_of_motion_on_constraint(const WhippleModel& model, const Vector8<T>& q,
                                                       const EomSpeeds<T>& speeds, const GeneralizedInputs<T>& tau) {
  EquationsOfMotion<T> eom;
  eom.q = q;
  eom.theta_B = q[kThetaB];
  const auto u =
      rates_on_the_constraints(model, eom.q, speeds[kEomPhiDot], speeds[kEomDeltaDot], speeds[kEomThetaRDot]);
  if (!u) {
    throw NoConfigurationError(concat({"steer delta = ", format_exact(value_of(q[kDelta])),
                                       " rad: the speeds phi_dot, delta_dot, theta_R_dot do not determine the motion "
                                       "here (the front wheel is crosswise to the line between the contacts)"}));
  }
  eom.u = *u;

  // Accelerations and multipliers from the Newton-Euler equations and G u' = -G_dot u. The
  // matrix is regular where G has full row rank (checked above) and M is positive definite
  // on the constraints' null space, i.e. every allowed motion has kinetic energy.
  const TreeState<T> state = tree_state(model, eom.q, eom.u);
  const auto solved = constrained_accelerations(model, state, dynamics_terms(model, state, tau));
  if (!solved) throw singular_mass_error();
  eom.u_dot = solved->u_dot;
  eom.lambda = solved->lambda;
  eom.contact_forces = contact_forces(model, state, eom.u_dot, eom.lambda);
  return eom;
}

WHIPPLE_FOR_EACH_SCALAR(WHIPPLE_EOM_INSTANTIATIONS, )

}  // namespace whipple
