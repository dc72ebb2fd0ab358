// Tolerance proportionality and consistent events: the global error against a tight run
// falls steadily as rtol goes from 1e-4 to 1e-12, on the section 8 run and on a leaned,
// steered start; a lift-off is found at the same time at every tolerance, to within the
// integration error, and the sample at the event agrees with it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "test_simulation_support.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

/// Largest difference of the final coordinates x_P, y_P, psi, phi, theta_B, delta [m, rad].
double final_state_error(const SimulationResult& run, const SimulationResult& reference) {
  double error = 0.0;
  for (int k : {kXP, kYP, kPsi, kPhi, kThetaB, kDelta}) {
    error = std::max(error, std::abs(run.summary.final.q[k] - reference.summary.final.q[k]));
  }
  return error;
}

SimulationResult run_at(SimulationOptions options, double rtol) {
  options.rtol = rtol;
  options.atol = 1e-2 * rtol;  // the defaults' ratio
  return simulate(options);
}

void expect_error_falls_with_rtol(const SimulationOptions& start, const char* name) {
  const SimulationResult reference = run_at(start, 1e-13);
  ASSERT_EQ(reference.summary.status, SimulationStatus::completed) << reference.summary.message;
  std::vector<double> errors;
  for (double rtol = 1e-4; rtol > 1e-12 / 2; rtol /= 10) {
    const SimulationResult run = run_at(start, rtol);
    ASSERT_EQ(run.summary.status, SimulationStatus::completed) << name << " rtol " << rtol;
    errors.push_back(final_state_error(run, reference));
    std::printf("%s: rtol %.0e, %ld steps, final-state error %.2e, energy drift %.1e\n", name, rtol, run.summary.steps,
                errors.back(), run.summary.energy.max_relative_drift);
  }
  // Monotonic within a factor of 3 from one decade to the next (measured: every decade
  // lowers it, by 2 to 20 times) ...
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], 3.0 * errors[i - 1]) << name << " step " << i;
  // ... and proportional overall: eight decades of rtol give at least six of error
  // (measured: 6.9 and 6.95).
  EXPECT_LT(errors.back(), 1e-6 * errors.front()) << name;
}

TEST(SimulationConvergence, ErrorFallsWithRtolOnTheSection8Run) {
  expect_error_falls_with_rtol(test::section8_options(), "section 8");
}

TEST(SimulationConvergence, ErrorFallsWithRtolOnALeanedSteeredStart) {
  SimulationOptions start;
  start.initial = {.phi = 0.3, .delta = 0.1, .phi_dot = 0.0, .v = 6.0};
  start.duration = 3.0;
  expect_error_falls_with_rtol(start, "lean 0.3, steer 0.1, 6 m/s");
}

TEST(SimulationEvents, LiftOffTimeConvergesWithTheToleranceAndItsSampleAgrees) {
  // At 2 m/s from a steer of 0.05 rad the bicycle steers into a turn so tight that the rear
  // wheel's normal force reaches zero near t = 1.2747 s.
  SimulationOptions start;
  start.initial = {.delta = 0.05, .phi_dot = 0.0, .v = 2.0};
  start.duration = 2.0;
  std::vector<double> times;
  for (double rtol : {1e-8, 1e-10, 1e-12}) {
    const SimulationResult run = run_at(start, rtol);
    ASSERT_EQ(run.summary.status, SimulationStatus::fell) << run.summary.message;
    ASSERT_NE(run.summary.message.find("rear wheel's normal force"), std::string::npos) << run.summary.message;
    times.push_back(run.summary.t_end);
    // The event's own sample sits on the root: its rear normal force is zero to IDA's root
    // tolerance (a normal force of 1e-6 of the weight); no earlier sample is negative.
    const double weight = WhippleModel(start.bicycle).geometry().mT * WhippleModel(start.bicycle).geometry().g;
    EXPECT_LT(std::abs(run.trajectory.back().contact.rear.normal), 1e-6 * weight) << "rtol " << rtol;
    for (const TrajectorySample& s : run.trajectory) EXPECT_GE(s.contact.rear.normal, -1e-6 * weight) << "t " << s.t;
    std::printf("rtol %.0e: lift-off at t = %.15f s\n", rtol, times.back());
  }
  // Converging: each tighter tolerance moves the time less (measured: 3e-8 s, then 4e-10 s),
  // and the loosest is within its integration error, 1e-7 s, of the tightest.
  EXPECT_LT(std::abs(times[2] - times[1]), std::abs(times[1] - times[0]));
  EXPECT_LT(std::abs(times[0] - times[2]), 1e-7);
}

}  // namespace
}  // namespace whipple
