// Exact properties of the simulated motion: upright straight running stays upright.
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace whipple
