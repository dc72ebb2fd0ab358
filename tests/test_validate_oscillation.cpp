// The lean period read off a trajectory (validation/oscillation.hpp), on a damped sinusoid
// whose up-crossings are known exactly: phi_dot = exp(sigma t) sin(omega t) is zero at
// t = k pi / omega, crossing upwards at even k, so the period is 2 pi / omega.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "validation/oscillation.hpp"
#include "whipple/common/error.hpp"

namespace {

using namespace whipple;

// The section 8 run's weave, roughly: sigma = -0.35 1/s, omega = 3.87 rad/s, sampled as the
// simulator does (every 0.01 s).
constexpr double kSigma = -0.35, kOmega = 3.87, kStep = 0.01;

Trajectory damped_sine(double duration) {
  Trajectory trajectory;
  for (int k = 0; k * kStep <= duration + 1e-12; ++k) {
    TrajectorySample s{};  // value-initialized: contact forces and energies 0
    s.t = k * kStep;
    s.q.setZero();
    s.u.setZero();
    s.u[kPhi] = std::exp(kSigma * s.t) * std::sin(kOmega * s.t);
    s.phi_ddot = std::exp(kSigma * s.t) * (kSigma * std::sin(kOmega * s.t) + kOmega * std::cos(kOmega * s.t));
    trajectory.push_back(s);
  }
  return trajectory;
}

TEST(ValidationOscillation, UpcrossingsAreTheExactZerosOfADampedSine) {
  const std::vector<double> times = validation::lean_rate_upcrossings(damped_sine(10.0), 1.0);
  ASSERT_EQ(times.size(), 6u);  // t = 2 pi k / omega for k = 1..6 lie in [1, 10] s
  for (std::size_t j = 0; j < times.size(); ++j) {
    // Cubic Hermite interpolation errs by about h^4 omega^4 / 384 = 6e-9 times the envelope,
    // over a slope of omega times the envelope: about 1.5e-9 s, within 1e-8 s.
    EXPECT_NEAR(times[j], 2.0 * std::numbers::pi * static_cast<double>(j + 1) / kOmega, 1e-8);
  }
}

TEST(ValidationOscillation, PeriodIsTwoPiOverOmegaAndAnErrorWithoutTwoCrossings) {
  EXPECT_NEAR(validation::lean_rate_period(damped_sine(10.0), 0.0), 2.0 * std::numbers::pi / kOmega, 1e-8);
  EXPECT_THROW(validation::lean_rate_period(damped_sine(1.0), 0.0), ComputationError);
}

}  // namespace
