// The nonlinear simulation near upright against the paper's linearized model (5.3): a small
// roll-rate perturbation follows the linear response exp(A t) x0, and the upright static
// normal forces are those of Appendix A.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <unsupported/Eigen/MatrixFunctions>

#include "test_simulation_support.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple {
namespace {

TEST(SimulationLinear, SmallRollRateFollowsTheLinearResponse) {
  SimulationOptions options = test::section8_options();
  options.initial.phi_dot = 1e-5;  // required: "for phi_dot(0) = 1e-5"
  const SimulationResult run = simulate(options);
  ASSERT_EQ(run.summary.status, SimulationStatus::completed) << run.summary.message;

  const BicycleParameters& p = options.bicycle;
  const Eigen::Matrix4d A = state_matrix(linear_model(p), options.initial.v, p.g);
  const Eigen::Vector4d x0(0.0, 0.0, options.initial.phi_dot, 0.0);  // (phi, delta, phi', delta')
  double amplitude_phi = 0.0, amplitude_delta = 0.0, error_phi = 0.0, error_delta = 0.0;
  for (const TrajectorySample& s : run.trajectory) {
    const Eigen::Vector4d x = (A * s.t).exp() * x0;
    amplitude_phi = std::max(amplitude_phi, std::abs(x[0]));
    amplitude_delta = std::max(amplitude_delta, std::abs(x[1]));
    error_phi = std::max(error_phi, std::abs(s.q[kPhi] - x[0]));
    error_delta = std::max(error_delta, std::abs(s.q[kDelta] - x[1]));
  }
  // Required: "to a relative 1e-4", relative to each response's largest value over the run.
  // The nonlinear terms are of the relative size of the amplitude itself (1e-5 rad/s over
  // the weave's 3.9 rad/s: about 3e-6 rad), far below; the rest is IDA's error.
  EXPECT_LT(error_phi, 1e-4 * amplitude_phi);
  EXPECT_LT(error_delta, 1e-4 * amplitude_delta);
  std::printf("phi_dot(0) = 1e-5 against exp(A t) x0: relative error lean %.3e, steer %.3e\n",
              error_phi / amplitude_phi, error_delta / amplitude_delta);
}

TEST(SimulationLinear, UprightStaticNormalForcesAreThoseOfAppendixA) {
  const BicycleParameters p = benchmark_bicycle().values;
  const double mT = p.mR + p.mB + p.mH + p.mF;                      // (A 1)
  const double xT = (p.xB * p.mB + p.xH * p.mH + p.w * p.mF) / mT;  // (A 2)
  const double front = mT * p.g * xT / p.w;
  for (const double v : {0.0, 2.0, 4.6, 8.0}) {  // required: "at any speed"
    SimulationOptions options;
    options.initial = {.v = v};
    options.duration = 1.0;
    const SimulationResult run = simulate(options);
    ASSERT_EQ(run.summary.status, SimulationStatus::completed) << run.summary.message;
    for (const TrajectorySample& s : run.trajectory) {
      // Rounding of sums of forces of ~900 N: 1e-12 relative.
      ASSERT_NEAR(s.contact.front.normal, front, 1e-12 * mT * p.g) << "v = " << v << ", t = " << s.t;
      ASSERT_NEAR(s.contact.rear.normal, mT * p.g - front, 1e-12 * mT * p.g) << "v = " << v;
      ASSERT_NEAR(s.contact.front.lateral, 0.0, 1e-12 * mT * p.g) << "v = " << v;
      ASSERT_NEAR(s.contact.rear.longitudinal, 0.0, 1e-12 * mT * p.g) << "v = " << v;
    }
  }
}

}  // namespace
}  // namespace whipple
