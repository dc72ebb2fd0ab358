#include "whipple/simulation/trajectory.hpp"

#include <cmath>

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {

namespace {
/// Why the accelerations of `s` have no solution.
[[noreturn]] void throw_unsolvable(const StateOnConstraints& s) {
  // With the split's block of G regular, G has full row rank and what failed is N^T M N: an
  // allowed motion without kinetic energy, a property of the bicycle, not of the state.
  if (s.motions.regular()) throw singular_mass_error();
  throw NoConfigurationError("the contact constraints are degenerate (the front axle is vertical)");
}
}  // namespace

StateForces state_forces(const WhippleModel& model, const StateOnConstraints& s, const GeneralizedInputs<double>& tau) {
  const auto solved = constrained_accelerations(model, s, tau);
  if (!solved) throw_unsolvable(s);
  return {solved->u_dot, contact_forces(model, s.tree, solved->u_dot, solved->lambda)};
}

StateForces state_forces(const WhippleModel& model, const StateOnConstraints& s, const Vector8<double>& u_dot,
                         const GeneralizedInputs<double>& tau) {
  const auto lambda = constraint_multipliers(model, s, u_dot, tau);
  if (!lambda) throw NoConfigurationError("the rate split's dependent block of G is singular");
  return {u_dot, contact_forces(model, s.tree, u_dot, *lambda)};
}

StateForces state_forces(const WhippleModel& model, const Vector8<double>& q, const Vector8<double>& u,
                         const GeneralizedInputs<double>& tau, const SpeedPartition& partition) {
  return state_forces(model, state_on_constraints(model, q, u, partition), tau);
}

const char* to_string(SampleContent content) {
  switch (content) {
    case SampleContent::state:
      return "state";
    case SampleContent::energy:
      return "energy";
    case SampleContent::accelerations:
      return "accelerations";
    case SampleContent::everything:
      return "everything";
  }
  return "unknown";
}

TrajectorySample make_sample(const WhippleModel& model, double t, const StateOnConstraints& state,
                             const GeneralizedInputs<double>& tau, SampleContent content) {
  const Vector8<double>& q = state.q;
  const Vector8<double>& u = state.u;
  TrajectorySample s;
  s.t = t;
  s.q = q;
  s.u = u;
  s.v = -model.geometry().rR * u[kThetaR];  // v = -rR dtheta_R/dt (section 3(b))
  s.inputs = tau;
  s.content = content;
  s.split = state.motions.partition();
  if (content == SampleContent::state) return s;

  const Energy<double> e = energy(model, state.tree, u);
  const ConstraintVector<double> contact_velocity = state.G * u;
  s.kinetic = e.kinetic;
  s.potential = e.potential;
  s.total = e.total();
  s.holonomic_residual = std::abs(state.tree.p_CF[2]);  // Phi: the front contact's height
  s.nonholonomic_residual = contact_velocity.tail<4>().cwiseAbs().maxCoeff();
  s.vertical_velocity_residual = std::abs(contact_velocity[0]);
  if (content == SampleContent::energy) return s;

  if (content == SampleContent::accelerations) {
    // Kane's accelerations alone, the first half of state_forces' solve (the same numbers).
    const auto u_dot = kane_accelerations(model, state.tree, state.motions, tau);
    if (!u_dot) throw_unsolvable(state);
    s.phi_ddot = (*u_dot)[kPhi];
    s.delta_ddot = (*u_dot)[kDelta];
    return s;
  }
  const StateForces forces = state_forces(model, state, tau);
  s.phi_ddot = forces.u_dot[kPhi];
  s.delta_ddot = forces.u_dot[kDelta];
  s.contact = forces.contact;
  return s;
}

TrajectorySample complete_sample(const WhippleModel& model, const TrajectorySample& s) {
  if (s.content == SampleContent::everything) return s;
  return make_sample(model, s.t, state_on_constraints(model, s.q, s.u, s.split), s.inputs);
}

}  // namespace whipple
