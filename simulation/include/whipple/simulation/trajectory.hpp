// One sample of a simulated run at an output time, and the trajectory of all samples.
#pragma once

#include <vector>

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple {

/// What a run's samples hold (SimulationOptions::sample_content), each level what the one
/// before it holds and more; the caller asks for what it reads. complete_sample gives the rest
/// afterwards, to the bit what the run would have computed.
enum class SampleContent {
  state,          ///< t, q, u, v, the inputs and the rate split
  energy,         ///< and the energies and the constraint residuals
  accelerations,  ///< and phi_ddot, delta_ddot
  everything,     ///< and the contact forces
};

/// "state", "energy", "accelerations", "everything".
const char* to_string(SampleContent content);

/// Everything the outputs report at one time (what `content` says the run computed; the
/// other fields are zero).
struct TrajectorySample {
  double t{};                                         ///< time [s]
  Vector8<double> q = Vector8<double>::Zero();        ///< the eight coordinates [m, rad], by Coordinate
  Vector8<double> u = Vector8<double>::Zero();        ///< their rates [m/s, rad/s]
  double v{};                                         ///< forward speed -rR dtheta_R/dt [m/s]
  double phi_ddot{};                                  ///< lean acceleration [rad/s^2]
  double delta_ddot{};                                ///< steer acceleration [rad/s^2]
  GeneralizedInputs<double> inputs;                   ///< the torques applied at this time and state [N m]
  ContactForces<double> contact{};                    ///< ground forces on the wheels, heading frames [N]
  double kinetic{};                                   ///< kinetic energy [J]
  double potential{};                                 ///< potential energy -sum m_i g z_i [J]
  double total{};                                     ///< kinetic + potential [J]
  double holonomic_residual{};                        ///< |Phi(q)|: front contact height [m]
  double nonholonomic_residual{};                     ///< max of the four horizontal contact velocities |G u| [m/s]
  double vertical_velocity_residual{};                ///< |Phi_q u|: front contact vertical velocity [m/s]
  SampleContent content = SampleContent::everything;  ///< which of the fields above were computed
  /// The rate split the accelerations and contact forces are (or would be) computed in:
  /// another split gives them to rounding only.
  SpeedPartition split{{kPhi, kDelta, kThetaR}, {kXP, kYP, kPsi, kThetaB, kThetaF}};
};

using Trajectory = std::vector<TrajectorySample>;

/// The accelerations and contact forces of a state on the constraints, by Kane's equations
/// for a rate split (constrained_accelerations.hpp), exact to rounding.
struct StateForces {
  Vector8<double> u_dot;          ///< the eight accelerations
  ContactForces<double> contact;  ///< ground forces on the wheels, heading frames [N]
};

/// At a state on the constraints, with the inputs tau.
/// @throws NoConfigurationError where the constraints are degenerate (the front axle
///   vertical); NonlinearModelError (singular_mass_error) where the mass matrix is singular on
///   the allowed motions.
StateForces state_forces(const WhippleModel& model, const StateOnConstraints& s, const GeneralizedInputs<double>& tau);

/// With the state's accelerations u_dot already known (Kane's, for the same inputs: the
/// multipliers rely on them, constraint_multipliers).
/// @throws NoConfigurationError where the split's block of G is singular.
StateForces state_forces(const WhippleModel& model, const StateOnConstraints& s, const Vector8<double>& u_dot,
                         const GeneralizedInputs<double>& tau);

/// At (q, u) with the inputs tau. @throws as the state_forces above.
StateForces state_forces(const WhippleModel& model, const Vector8<double>& q, const Vector8<double>& u,
                         const GeneralizedInputs<double>& tau, const SpeedPartition& partition);

/// The sample at time t of a state on the constraints with inputs tau, holding `content`. The
/// accelerations and contact forces are those of the state itself in its rate split
/// (kane_accelerations, state_forces). @throws as state_forces (from the accelerations on).
TrajectorySample make_sample(const WhippleModel& model, double t, const StateOnConstraints& s,
                             const GeneralizedInputs<double>& tau, SampleContent content = SampleContent::everything);

/// The sample `s` of a run of `model` with everything: what it omits computed from its state
/// (q, u, its split and inputs) by make_sample, bit for bit what the run would have computed.
/// @throws as make_sample.
TrajectorySample complete_sample(const WhippleModel& model, const TrajectorySample& s);

}  // namespace whipple
