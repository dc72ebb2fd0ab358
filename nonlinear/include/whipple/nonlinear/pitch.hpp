// The pitch solve: theta_B from the holonomic constraint Phi(phi, theta_B, delta) = 0, the
// front contact's height (section 3(b): the front wheel touches the ground at the rim point
// lowest in the ground normal). Phi does not depend on x_P, y_P, psi or the wheel angles.
//
// In double: march from theta_B = 0 (the upright reference configuration) in the downhill
// direction of |Phi| until Phi changes sign, then Newton safeguarded by bisection inside that
// bracket (the uphill direction only if the downhill march meets no root), so the root
// found is the one the reference configuration deforms into. For a Jet scalar: solve the
// values in double, then one Newton step in T gives the derivatives of the implicit
// function (dtheta_B = -Phi_x dx / Phi_theta), exact. Defined in pitch.cpp, compiled there
// for the Jets of scalar.hpp.
#pragma once

#include "whipple/nonlinear/kinematics.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/scalar.hpp"

namespace whipple {

/// theta_B with the front wheel on the ground, in double.
/// @throws NoConfigurationError naming the input (lean phi or steer delta) that keeps the
///   front wheel off the ground, or that is not finite.
double solve_pitch(const WhippleModel& model, double phi, double delta);

/// theta_B by Newton's method from `theta_guess`, a root of a nearby configuration (the
/// explicit integrator's previous stage), so that the root stays on the branch the motion
/// is on; the global solve above where Newton does not converge in a few steps.
/// @throws NoConfigurationError as the global solve.
double solve_pitch_from(const WhippleModel& model, double phi, double delta, double theta_guess);

/// The same with the rotations of (phi, delta) already formed (lean_steer_rotations), which
/// the pose at the root takes too (tree_geometry).
double solve_pitch_from(const WhippleModel& model, const LeanSteerRotations<double>& joints, double phi, double delta,
                        double theta_guess);

/// theta_B for any scalar T (double or ceres::Jet): the double root, then one Newton step in
/// T on the residual's derivative part only, theta_B = theta_0 - (Phi - value(Phi)) / Phi_theta,
/// so that the value stays exactly the double root and a Jet carries the derivatives of the
/// implicit function theta_B(phi, delta), -Phi_x dx / Phi_theta (exact at the root).
/// @throws NoConfigurationError as the double overload.
template <class T>
T solve_pitch(const WhippleModel& model, const T& phi, const T& delta);

#define WHIPPLE_PITCH_INSTANTIATIONS(prefix, T) prefix template T solve_pitch(const WhippleModel&, const T&, const T&);
WHIPPLE_FOR_EACH_JET(WHIPPLE_PITCH_INSTANTIATIONS, extern)

}  // namespace whipple
