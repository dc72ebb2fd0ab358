// The equations of motion as an ODE in independent coordinates and speeds, for the explicit
// integrator (erk_simulation.cpp). The state
//   x = (x_P, y_P, psi, phi, delta, theta_R, theta_F, u_I)
// holds the seven coordinates other than theta_B and the three independent rates u_I of a
// rate split with theta_B's rate dependent (speed_partition.hpp). At each evaluation:
// theta_B from Phi(phi, theta_B, delta) = 0 by Newton's method warm-started at the last pitch
// (pitch.hpp); the other rates u = N u_I from G u = 0; the accelerations by Kane's equations
// for the split, a 3 x 3 solve (constrained_accelerations.hpp). The state is on the
// constraints by construction: nothing drifts off them but the pitch solve's round-off.
// No fixed split is regular everywhere, so the split is part of the model and the caller
// changes it (re-expressing x) when the pivots ask (generalized coordinate partitioning).
#pragma once

#include <array>
#include <functional>

#include <Eigen/Core>

#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/speed_partition.hpp"

namespace whipple::ode {

inline constexpr int kSize = 10;   ///< unknowns of the ODE
inline constexpr int kSpeeds = 7;  ///< index of the first independent rate in x (after kFreeCoordinates)

using Vector = Eigen::Matrix<double, kSize, 1>;

/// The right-hand side's work at one (t, x): the state, its inputs and accelerations.
struct Evaluation {
  StateOnConstraints state;
  GeneralizedInputs<double> tau;
  Vector8<double> u_dot;  ///< the eight accelerations
};

/// The model with its rate split and the pitch it warm-starts from (mutable workspace: one
/// per integration, not shared between threads). The last two evaluations used are kept:
/// the step's end is asked for by the integrator (the next step's first slope), the root
/// functions and the run's residual and split checks, and is solved once; the dense
/// output's three extra stages, once per step, replace both.
class OdeModel {
 public:
  /// The generalized inputs at (t, q, u).
  using Inputs = std::function<GeneralizedInputs<double>(double, const Vector8<double>&, const Vector8<double>&)>;

  /// @param partition a split with theta_B dependent; @param theta_B a pitch near the start's.
  OdeModel(const WhippleModel& model, const SpeedPartition& partition, double theta_B, Inputs inputs);

  const WhippleModel& model() const { return model_; }
  const SpeedPartition& partition() const { return partition_; }
  void set_partition(const SpeedPartition& partition);

  /// x of the state (q, u) for the current split.
  Vector pack(const Vector8<double>& q, const Vector8<double>& u) const;

  /// The state x stands for, solved afresh. @throws NoConfigurationError where the pitch
  /// cannot be solved or the split's dependent block is singular.
  StateOnConstraints unpack(const double* x);

  /// The evaluation at (t, x), valid until another (t, x) that is not kept is asked for (a
  /// new evaluation replaces the one used less recently).
  /// @throws NoConfigurationError as unpack, or where N^T M N is not positive definite.
  const Evaluation& evaluate(double t, const double* x);

  /// dx/dt at (t, x). @throws as evaluate().
  void derivative(double t, const double* x, double* x_dot);

 private:
  struct Kept;
  /// The state and accelerations at (t, x).
  Kept& kept_at(double t, const double* x);
  void unpack_into(const double* x, StateOnConstraints& s);

  const WhippleModel& model_;
  SpeedPartition partition_;
  Inputs inputs_;
  // Newton's next start: the last pitch solved, moved to first order along the implicit
  // function theta_B(phi, delta) (slopes -Phi_phi / Phi_theta, -Phi_delta / Phi_theta).
  double theta_B_;
  double phi_ = 0.0, delta_ = 0.0;
  double dtheta_dphi_ = 0.0, dtheta_ddelta_ = 0.0;
  // The kept evaluations with their (t, x); a new one replaces the older.
  struct Kept {
    bool valid = false;
    Evaluation evaluation;
    double t = 0.0;
    Vector x;
  };
  std::array<Kept, 2> kept_;
  int older_ = 0;
};

}  // namespace whipple::ode
