// How a simulation run refuses bad input (typed exceptions naming the field and the rule)
// and how it ends when it does not reach its duration: "fell" at the exact event time, or
// "failed" with the message, the trajectory so far kept in both cases.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "test_simulation_support.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {
namespace {

using ::testing::HasSubstr;

template <class Error>
std::string refusal(const SimulationOptions& options) {
  try {
    simulate(options);
  } catch (const Error& error) {
    return error.what();
  }
  ADD_FAILURE() << "no " << typeid(Error).name() << " thrown";
  return {};
}

TEST(SimulationInput, NonPositiveDurationIsRefused) {
  for (const double duration : {-1.0, 0.0}) {
    SimulationOptions options;
    options.duration = duration;
    EXPECT_THAT(refusal<SimulationOptionsError>(options), HasSubstr("duration"));
  }
}

TEST(SimulationInput, NonPositiveOrAbsurdToleranceIsRefused) {
  for (const double rtol : {0.0, -1e-9, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    SimulationOptions options;
    options.rtol = rtol;
    EXPECT_THAT(refusal<SimulationOptionsError>(options), HasSubstr("rtol"));
  }
  SimulationOptions options;
  options.atol = 0.0;
  EXPECT_THAT(refusal<SimulationOptionsError>(options), HasSubstr("atol"));
}

TEST(SimulationInput, NonFiniteInitialConditionIsRefused) {
  SimulationOptions options;
  options.initial.v = std::numeric_limits<double>::infinity();
  EXPECT_THAT(refusal<InitialConditionError>(options), HasSubstr("v"));
}

TEST(SimulationInput, InitialLeanBeyondTheFallLimitIsRefused) {
  SimulationOptions options;
  options.initial.phi = 1.3;  // the default fall limit is 1.2 rad
  EXPECT_THAT(refusal<SimulationOptionsError>(options), HasSubstr("lean"));
}

TEST(SimulationInput, ImpossibleConfigurationIsRefusedNamingTheInput) {
  SimulationOptions options;
  options.fall_limit = 1.56;
  options.initial.phi = 1.5;  // nearly flat: with this steer the front wheel is in the air
  options.initial.delta = 1.0;
  EXPECT_THAT(refusal<NoConfigurationError>(options), HasSubstr("steer"));
}

TEST(SimulationInput, ZeroWheelRadiusIsRefused) {
  SimulationOptions options;
  options.bicycle.rR = 0.0;
  EXPECT_THAT(refusal<NonlinearModelError>(options), HasSubstr("rR"));
}

TEST(SimulationEnd, FallStopsAtTheFallLimitAndKeepsTheTrajectory) {
  SimulationOptions options;
  options.initial.v = 1.0;  // below the weave speed: the bicycle falls over
  options.fall_limit = 0.5;
  options.duration = 10.0;
  const SimulationResult run = simulate(options);
  ASSERT_EQ(run.summary.status, SimulationStatus::fell);
  EXPECT_THAT(run.summary.message, HasSubstr("fall limit"));
  const TrajectorySample& last = run.trajectory.back();
  // IDA locates the root of fall_limit - |phi| to its tolerance (1e-10 rad at the defaults).
  EXPECT_NEAR(std::abs(last.q[kPhi]), options.fall_limit, 1e-9);
  EXPECT_LT(last.t, options.duration);
  EXPECT_EQ(run.summary.t_end, last.t);
  // Every output time before the fall is kept: 0, 0.01, ..., then the event time.
  EXPECT_EQ(run.trajectory.size(), static_cast<std::size_t>(std::floor(last.t / options.output_step)) + 2);
}

TEST(SimulationEnd, AnInputThatThrowsFailsTheRunWithoutCrossingIda) {
  SimulationOptions options;
  options.T_phi = [](double t, const Vector8<double>&, const Vector8<double>&) -> double {
    if (t > 0.5) throw std::runtime_error("lean torque table ends at 0.5 s");
    return 0.0;
  };
  const SimulationResult run = simulate(options);  // the exception must not escape
  EXPECT_EQ(run.summary.status, SimulationStatus::failed);
  EXPECT_THAT(run.summary.message, HasSubstr("lean torque table ends at 0.5 s"));
  ASSERT_FALSE(run.trajectory.empty());
  EXPECT_LE(run.trajectory.back().t, 0.5);
  EXPECT_GE(run.trajectory.back().t, 0.49);  // the samples up to the failure are kept
}

TEST(SimulationEnd, AnInputThatThrowsInAnExplicitRunRepeatedByIdaFailsTheRun) {
  SimulationOptions options;
  options.integrator = Integrator::erk;
  int calls_after_failure = 0;
  bool failed_once = false;
  // Throws past 0.5 s and, once it has, at every call: also at t = 0 of IDA's repetition.
  options.T_delta = [&](double t, const Vector8<double>&, const Vector8<double>&) -> double {
    if (failed_once) ++calls_after_failure;
    if (failed_once || t > 0.5) {
      failed_once = true;
      throw std::runtime_error("steer torque unavailable");
    }
    return 0.0;
  };
  const SimulationResult run = simulate(options);  // the exception must not escape
  EXPECT_EQ(run.summary.status, SimulationStatus::failed);
  EXPECT_EQ(run.summary.integrator, Integrator::ida);
  EXPECT_EQ(run.summary.message, "an input threw at t = 0 s: steer torque unavailable");
  EXPECT_GE(calls_after_failure, 1);
}

TEST(SimulationEnd, AnInputThatThrowsAtTheStartFailsTheRun) {
  SimulationOptions options;
  options.T_delta = [](double, const Vector8<double>&, const Vector8<double>&) -> double {
    throw std::runtime_error("no steer torque");
  };
  const SimulationResult run = simulate(options);  // neither the start nor the sample throws out
  EXPECT_EQ(run.summary.status, SimulationStatus::failed);
  EXPECT_THAT(run.summary.message, HasSubstr("no steer torque"));
  EXPECT_TRUE(run.trajectory.empty());
}

TEST(SimulationEnd, AnInterruptStopsTheRunAtTheSampleItWasAskedAfter) {
  for (const Integrator integrator : {Integrator::ida, Integrator::erk}) {
    SimulationOptions options;
    options.integrator = integrator;
    int asked = 0;
    options.interrupt = [&asked] { return ++asked == 30; };  // after the 30th sample
    const SimulationResult run = simulate(options);
    EXPECT_EQ(run.summary.status, SimulationStatus::failed);
    EXPECT_TRUE(run.summary.interrupted);
    EXPECT_EQ(run.summary.integrator, integrator);  // an interrupted explicit run is not repeated by IDA
    EXPECT_EQ(asked, 30);
    ASSERT_EQ(run.trajectory.size(), 30u);  // the samples up to the interrupt are kept
    EXPECT_EQ(run.trajectory.back().t, 29 * options.output_step);
    EXPECT_EQ(run.summary.message, "interrupted at t = 0.28999999999999998 s");
  }
}

TEST(SimulationEnd, AnInterruptThatNeverAsksToStopChangesNothing) {
  SimulationOptions options;
  const SimulationResult plain = simulate(options);
  options.interrupt = [] { return false; };
  const SimulationResult asked = simulate(options);
  EXPECT_EQ(asked.summary.status, SimulationStatus::completed);
  EXPECT_FALSE(asked.summary.interrupted);
  ASSERT_EQ(asked.trajectory.size(), plain.trajectory.size());
  EXPECT_EQ(asked.trajectory.back().q, plain.trajectory.back().q);  // bit for bit
}

}  // namespace
}  // namespace whipple
