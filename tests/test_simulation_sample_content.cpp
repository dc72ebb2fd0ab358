// The samples' content (SimulationOptions::sample_content, trajectory.hpp): a run that asks
// for less computes less, and complete_sample gives the rest afterwards from the sample's
// state, bit for bit what a run asking for everything computes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

// Exact equality throughout: the quantities are computed by the same functions from the same
// bits (the state, its rate split and its inputs), so any difference, even of rounding, is a
// fault.
void expect_same_sample(const TrajectorySample& a, const TrajectorySample& b) {
  EXPECT_EQ(a.t, b.t);
  for (int i = 0; i < kCoordinateCount; ++i) {
    EXPECT_EQ(a.q[i], b.q[i]) << "q " << i << " at t = " << a.t;
    EXPECT_EQ(a.u[i], b.u[i]) << "u " << i << " at t = " << a.t;
  }
  EXPECT_EQ(a.v, b.v);
  EXPECT_EQ(a.phi_ddot, b.phi_ddot) << "at t = " << a.t;
  EXPECT_EQ(a.delta_ddot, b.delta_ddot) << "at t = " << a.t;
  EXPECT_EQ(a.inputs.T_phi, b.inputs.T_phi);
  EXPECT_EQ(a.inputs.T_delta, b.inputs.T_delta);
  EXPECT_EQ(a.inputs.T_thetaR, b.inputs.T_thetaR);
  for (const auto& [x, y] : {std::pair{a.contact.rear, b.contact.rear}, std::pair{a.contact.front, b.contact.front}}) {
    EXPECT_EQ(x.longitudinal, y.longitudinal) << "at t = " << a.t;
    EXPECT_EQ(x.lateral, y.lateral) << "at t = " << a.t;
    EXPECT_EQ(x.normal, y.normal) << "at t = " << a.t;
  }
  EXPECT_EQ(a.kinetic, b.kinetic);
  EXPECT_EQ(a.potential, b.potential);
  EXPECT_EQ(a.total, b.total);
  EXPECT_EQ(a.holonomic_residual, b.holonomic_residual);
  EXPECT_EQ(a.nonholonomic_residual, b.nonholonomic_residual);
  EXPECT_EQ(a.vertical_velocity_residual, b.vertical_velocity_residual);
  EXPECT_EQ(a.split.independent, b.split.independent);
  EXPECT_EQ(a.content, b.content);
}

/// The section 8 run with a steer torque (so that the inputs are not zero), 2 s.
SimulationOptions run_options(Integrator integrator, SampleContent content) {
  SimulationOptions options;
  options.integrator = integrator;
  options.duration = 2.0;
  options.T_delta = [](double t, const Vector8<double>&, const Vector8<double>& u) {
    return 0.1 * std::sin(3.0 * t) - 0.01 * u[kDelta];
  };
  options.sample_content = content;
  return options;
}

class SampleContentTest : public ::testing::TestWithParam<Integrator> {};

TEST_P(SampleContentTest, EveryLevelCompletesToTheSamplesOfEverythingBitForBit) {
  const SimulationResult full = simulate(run_options(GetParam(), SampleContent::everything));
  ASSERT_EQ(full.summary.status, SimulationStatus::completed) << full.summary.message;
  const WhippleModel model(SimulationOptions{}.bicycle);
  for (SampleContent content : {SampleContent::state, SampleContent::energy, SampleContent::accelerations}) {
    SCOPED_TRACE(to_string(content));
    const SimulationResult part = simulate(run_options(GetParam(), content));
    ASSERT_EQ(part.trajectory.size(), full.trajectory.size());
    EXPECT_EQ(part.summary.steps, full.summary.steps);
    for (std::size_t k = 0; k < full.trajectory.size(); ++k) {
      EXPECT_EQ(part.trajectory[k].content, content);
      expect_same_sample(complete_sample(model, part.trajectory[k]), full.trajectory[k]);
    }
    expect_same_sample(part.summary.initial, full.summary.initial);
    expect_same_sample(part.summary.final, full.summary.final);
    EXPECT_EQ(part.summary.energy.final, full.summary.energy.final);
    if (content == SampleContent::state) {
      EXPECT_TRUE(std::isnan(part.summary.energy.max_relative_drift));  // not measured
      EXPECT_TRUE(std::isnan(part.summary.max_holonomic_residual));
    } else {
      EXPECT_EQ(part.summary.energy.max_relative_drift, full.summary.energy.max_relative_drift);
      EXPECT_EQ(part.summary.max_holonomic_residual, full.summary.max_holonomic_residual);
      EXPECT_EQ(part.summary.max_nonholonomic_residual, full.summary.max_nonholonomic_residual);
    }
  }
}

TEST_P(SampleContentTest, ASampleLeavesOutWhatItsLevelDoesNotCompute) {
  const SimulationResult run = simulate(run_options(GetParam(), SampleContent::energy));
  ASSERT_GT(run.trajectory.size(), 1u);
  const TrajectorySample& s = run.trajectory[1];
  EXPECT_NE(s.total, 0.0);
  EXPECT_EQ(s.phi_ddot, 0.0);  // the accelerations and contact forces are left zero
  EXPECT_EQ(s.contact.rear.normal, 0.0);
}

TEST_P(SampleContentTest, ARunKeepingItsEndsOnlyHasTheSummaryOfEverySample) {
  // The figures are taken as the samples are made: exact equality with the run that keeps
  // every sample, and with the maxima over its trajectory computed here.
  for (double speed : {4.6, 1.0}) {  // completes; falls by the front wheel's lift-off
    SCOPED_TRACE(speed);
    SimulationOptions options = run_options(GetParam(), SampleContent::energy);
    options.initial.v = speed;
    const SimulationResult all = simulate(options);
    options.keep_trajectory = false;
    const SimulationResult ends = simulate(options);
    ASSERT_EQ(ends.trajectory.size(), 2u);
    expect_same_sample(ends.trajectory.front(), all.trajectory.front());
    expect_same_sample(ends.trajectory.back(), all.trajectory.back());
    EXPECT_EQ(ends.summary.status, all.summary.status);
    EXPECT_EQ(ends.summary.message, all.summary.message);
    EXPECT_EQ(ends.summary.steps, all.summary.steps);
    EXPECT_EQ(ends.summary.t_end, all.summary.t_end);
    expect_same_sample(ends.summary.final, all.summary.final);
    double drift = 0.0, holonomic = 0.0, nonholonomic = 0.0;
    const double E0 = all.trajectory.front().total;
    for (const TrajectorySample& s : all.trajectory) {
      drift = std::max(drift, std::abs(s.total - E0) / std::abs(E0));
      holonomic = std::max(holonomic, s.holonomic_residual);
      nonholonomic = std::max({nonholonomic, s.nonholonomic_residual, s.vertical_velocity_residual});
    }
    for (const SimulationResult* run : {&all, &ends}) {
      EXPECT_EQ(run->summary.energy.max_relative_drift, drift);
      EXPECT_EQ(run->summary.max_holonomic_residual, holonomic);
      EXPECT_EQ(run->summary.max_nonholonomic_residual, nonholonomic);
    }
    EXPECT_GT(drift, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, SampleContentTest, ::testing::Values(Integrator::ida, Integrator::erk),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace whipple
