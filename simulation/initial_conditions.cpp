#include "whipple/simulation/initial_conditions.hpp"

#include <cmath>
#include <string>

#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple {

void validate_initial_conditions(const InitialConditions& i) {
  const std::pair<double, const char*> fields[] = {{i.x_P, "x_P"},
                                                   {i.y_P, "y_P"},
                                                   {i.psi, "psi"},
                                                   {i.phi, "phi"},
                                                   {i.delta, "delta"},
                                                   {i.theta_R, "theta_R"},
                                                   {i.theta_F, "theta_F"},
                                                   {i.phi_dot, "phi_dot"},
                                                   {i.delta_dot, "delta_dot"},
                                                   {i.v, "v"}};
  for (const auto& [value, field] : fields) {
    if (!std::isfinite(value))
      throw InitialConditionError(std::string("initial condition ") + field + " = " + format_exact(value) +
                                  " is not a finite number");
  }
}

ConsistentState consistent_state(const WhippleModel& model, const InitialConditions& initial) {
  validate_initial_conditions(initial);
  ConsistentState state;
  Vector8<double>& q = state.q;
  q[kXP] = initial.x_P;
  q[kYP] = initial.y_P;
  q[kPsi] = initial.psi;
  q[kPhi] = initial.phi;
  q[kDelta] = initial.delta;
  q[kThetaR] = initial.theta_R;
  q[kThetaF] = initial.theta_F;
  q[kThetaB] = solve_pitch(model, initial.phi, initial.delta);  // Phi(q) = 0

  // G(q) u = 0 solved for the five rates other than the chosen lean, steer and rear-wheel rates.
  // No solution where the front wheel is crosswise to the line between the contacts.
  const auto u = rates_on_the_constraints(model, q, initial.phi_dot, initial.delta_dot,
                                          -initial.v / model.geometry().rR);  // v = -rR dtheta_R/dt (section 3(b))
  if (!u)
    throw InitialConditionError("initial condition delta = " + format_exact(initial.delta) +
                                ": at this steer angle lean rate, steer rate and speed do not determine the other "
                                "rates (front wheel crosswise to the line between the contacts)");
  state.u = *u;
  return state;
}

}  // namespace whipple
