#include "whipple/nonlinear/initial_conditions.hpp"

#include <cmath>
#include <string>

#include <Eigen/LU>

#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple {

void validate_initial_conditions(const InitialConditions& i) {
  const std::pair<double, const char*> fields[] = {
      {i.x_P, "x_P"}, {i.y_P, "y_P"}, {i.psi, "psi"}, {i.phi, "phi"},
      {i.delta, "delta"}, {i.theta_R, "theta_R"}, {i.theta_F, "theta_F"},
      {i.phi_dot, "phi_dot"}, {i.delta_dot, "delta_dot"}, {i.v, "v"}};
  for (const auto& [value, field] : fields) {
    if (!std::isfinite(value))
      throw InitialConditionError(std::string("initial condition ") + field + " = " +
                                  format_exact(value) + " is not a finite number");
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

  // G(q) u = 0 split into the chosen rates (phi, delta, theta_R) and the other five.
  Vector8<double>& u = state.u;
  u.setZero();
  u[kPhi] = initial.phi_dot;
  u[kDelta] = initial.delta_dot;
  u[kThetaR] = -initial.v / model.geometry().rR;  // v = -rR dtheta_R/dt (section 3(b))
  const Eigen::Matrix<double, 5, 8> G = dynamics_terms(model, q, u, GeneralizedInputs<double>{}).G;
  constexpr int kDependent[5] = {kXP, kYP, kPsi, kThetaB, kThetaF};
  Eigen::Matrix<double, 5, 5> G_dependent;
  for (int j = 0; j < 5; ++j) G_dependent.col(j) = G.col(kDependent[j]);
  const Eigen::FullPivLU<Eigen::Matrix<double, 5, 5>> lu(G_dependent);
  // Singular where the front wheel is crosswise to the line between the contacts: there lean,
  // steer and rear-wheel rates stop being independent.
  if (!lu.isInvertible())
    throw InitialConditionError(
        "initial condition delta = " + format_exact(initial.delta) +
        ": at this steer angle lean rate, steer rate and speed do not determine the other "
        "rates (front wheel crosswise to the line between the contacts)");
  const Eigen::Matrix<double, 5, 1> u_dependent = lu.solve(-G * u);
  for (int j = 0; j < 5; ++j) u[kDependent[j]] = u_dependent[j];
  return state;
}

}  // namespace whipple
