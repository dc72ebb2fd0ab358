// Exact properties of the simulated motion: upright straight running stays upright, and the
// mirror image of a run is a run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_simulation_support.hpp"

namespace whipple {
namespace {

TEST(SimulationSymmetry, UprightStraightRunningStaysExactlyUpright) {
  for (const double v : {0.5, 2.0, 4.6, 8.0, -3.0}) {  // below, inside, above the stable range; backwards
    SimulationOptions options;
    options.initial = {.v = v};
    options.duration = 10.0;  // issue 3: "for 10 s"
    const SimulationResult run = simulate(options);
    ASSERT_EQ(run.summary.status, SimulationStatus::completed) << "v = " << v << ": " << run.summary.message;
    for (const TrajectorySample& s : run.trajectory) {
      // Exactly: every lateral term of the equations is a product with sin(0) = 0 or a
      // lateral rate 0, so no rounding can start a lateral motion.
      ASSERT_EQ(s.q[kPhi], 0.0) << "v = " << v << ", t = " << s.t;
      ASSERT_EQ(s.q[kDelta], 0.0) << "v = " << v << ", t = " << s.t;
      ASSERT_EQ(s.u[kPhi], 0.0) << "v = " << v << ", t = " << s.t;
      ASSERT_EQ(s.u[kDelta], 0.0) << "v = " << v << ", t = " << s.t;
      // Issue 3: "v constant to 1e-12" (IDA integrates the constant rates to rounding).
      ASSERT_NEAR(s.v, v, 1e-12) << "t = " << s.t;
    }
    EXPECT_EQ(run.trajectory.back().t, 10.0);
  }
}

TEST(SimulationSymmetry, MirroredInitialConditionsGiveTheMirroredRun) {
  SimulationOptions right = test::section8_options();
  right.initial.delta_dot = 0.3;  // a steer rate too, so that both lateral inputs are mirrored
  SimulationOptions left = right;
  left.initial.phi_dot = -right.initial.phi_dot;
  left.initial.delta_dot = -right.initial.delta_dot;
  const SimulationResult a = simulate(right), b = simulate(left);
  ASSERT_EQ(a.summary.status, SimulationStatus::completed) << a.summary.message;
  ASSERT_EQ(b.summary.status, SimulationStatus::completed) << b.summary.message;
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  // Mirroring in the x-z plane negates y_P, psi, phi, delta and keeps x_P, theta_B and the
  // wheel angles (section 3: the bodies are laterally symmetric).
  constexpr int kNegated[] = {kYP, kPsi, kPhi, kDelta};
  constexpr int kKept[] = {kXP, kThetaB, kThetaR, kThetaF};
  double worst = 0.0;
  for (std::size_t k = 0; k < a.trajectory.size(); ++k) {
    const TrajectorySample& r = a.trajectory[k];
    const TrajectorySample& l = b.trajectory[k];
    for (const int i : kNegated) {
      worst = std::max({worst, std::abs(r.q[i] + l.q[i]), std::abs(r.u[i] + l.u[i])});
    }
    for (const int i : kKept) {
      worst = std::max({worst, std::abs(r.q[i] - l.q[i]), std::abs(r.u[i] - l.u[i])});
    }
    worst = std::max(worst, std::abs(r.v - l.v));
  }
  // Issue 3: "to 1e-10" [m, rad, m/s, rad/s]. Measured: exactly 0, since the residual and
  // its central-difference Jacobian (dae_jacobian.hpp) are mirror-symmetric to the bit.
  EXPECT_LT(worst, 1e-10);
  std::printf("mirror symmetry: largest difference %.3e\n", worst);
}

}  // namespace
}  // namespace whipple
