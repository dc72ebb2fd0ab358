// Exact properties of the simulated motion: upright straight running stays upright, the
// mirror image of a run is a run, and the motion retraces itself when all velocities are
// reversed (the model has no dissipation).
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
    options.duration = 10.0;  // required: "for 10 s"
    const SimulationResult run = simulate(options);
    ASSERT_EQ(run.summary.status, SimulationStatus::completed) << "v = " << v << ": " << run.summary.message;
    for (const TrajectorySample& s : run.trajectory) {
      // Exactly: every lateral term of the equations is a product with sin(0) = 0 or a
      // lateral rate 0, so no rounding can start a lateral motion.
      ASSERT_EQ(s.q[kPhi], 0.0) << "v = " << v << ", t = " << s.t;
      ASSERT_EQ(s.q[kDelta], 0.0) << "v = " << v << ", t = " << s.t;
      ASSERT_EQ(s.u[kPhi], 0.0) << "v = " << v << ", t = " << s.t;
      ASSERT_EQ(s.u[kDelta], 0.0) << "v = " << v << ", t = " << s.t;
      // Required: "v constant to 1e-12" (IDA integrates the constant rates to rounding).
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
  // Required: "to 1e-10" [m, rad, m/s, rad/s]. Measured: exactly 0, since the residual and
  // its central-difference Jacobian (dae_jacobian.hpp) are mirror-symmetric to the bit.
  EXPECT_LT(worst, 1e-10);
  std::printf("mirror symmetry: largest difference %.3e\n", worst);
}

TEST(SimulationSymmetry, ReversingAllVelocitiesRetracesTheMotion) {
  // Retracing 2 s each way is out of reach in double precision. Reversed, the
  // stable castering root lambda = -13.3 1/s of the benchmark at 4.6 m/s (eigen_analysis)
  // becomes +13.3 1/s, so the backward run amplifies the forward run's error by
  // exp(13.3 T): 4e11 for T = 2 s (measured: 10 rad at the default tolerances, 0.1 at
  // rtol 1e-12, atol 1e-14). At T = 0.5 s the amplification is 800 and the bound holds.
  SimulationOptions forward = test::section8_options();
  forward.duration = 0.5;
  const SimulationResult there = simulate(forward);
  ASSERT_EQ(there.summary.status, SimulationStatus::completed) << there.summary.message;
  const TrajectorySample& end = there.trajectory.back();

  SimulationOptions backward = forward;
  backward.initial = {.x_P = end.q[kXP],
                      .y_P = end.q[kYP],
                      .psi = end.q[kPsi],
                      .phi = end.q[kPhi],
                      .delta = end.q[kDelta],
                      .theta_R = end.q[kThetaR],
                      .theta_F = end.q[kThetaF],
                      .phi_dot = -end.u[kPhi],
                      .delta_dot = -end.u[kDelta],
                      .v = -end.v};
  const SimulationResult back = simulate(backward);
  ASSERT_EQ(back.summary.status, SimulationStatus::completed) << back.summary.message;
  const TrajectorySample& start = there.trajectory.front();
  const TrajectorySample& returned = back.trajectory.back();
  double worst = 0.0;
  for (int i = 0; i < kCoordinateCount; ++i) {
    worst = std::max({worst, std::abs(returned.q[i] - start.q[i]), std::abs(returned.u[i] + start.u[i])});
  }
  // Required: "return to the start within 1e-7" [m, rad, m/s, rad/s]: the forward run's
  // global error (about 1e-10 at the defaults) times the amplification above.
  EXPECT_LT(worst, 1e-7);
  std::printf("time reversal: largest distance from the start %.3e\n", worst);
}

}  // namespace
}  // namespace whipple
