// The paper's section 8 run (benchmark bicycle, v = 4.6 m/s, phi_dot = 0.5 rad/s, 5 s) at the
// default tolerances: energy conservation, the constraints at every output time, the speed-up
// and the lean period of section 8, and the small-amplitude period against the linear weave.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "test_simulation_support.hpp"
#include "validation/oscillation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple {
namespace {

const SimulationResult& section8_run() {
  static const SimulationResult result = simulate(test::section8_options());
  return result;
}

TEST(SimulationSection8, EnergyIsConservedAndTheConstraintsHoldAtEveryOutputTime) {
  const SimulationResult& run = section8_run();
  ASSERT_EQ(run.summary.status, SimulationStatus::completed) << run.summary.message;
  ASSERT_EQ(run.trajectory.size(), 501u);  // t = 0, 0.01, ..., 5
  const double E0 = run.trajectory.front().total;
  double drift = 0.0, holonomic = 0.0, contact_velocity = 0.0;
  for (const TrajectorySample& s : run.trajectory) {
    drift = std::max(drift, std::abs(s.total - E0) / E0);
    holonomic = std::max(holonomic, s.holonomic_residual);
    contact_velocity = std::max({contact_velocity, s.nonholonomic_residual, s.vertical_velocity_residual});
  }
  // Required: "the total energy stays within 1e-9 of its initial value, relative, at the
  // default tolerances" (the model has no dissipation and no inputs here).
  EXPECT_LT(drift, 1e-9);
  // Required: "the holonomic residual stays below 1e-12 m and the contact-velocity residuals
  // below 1e-12 m/s at every output time".
  EXPECT_LT(holonomic, 1e-12);
  EXPECT_LT(contact_velocity, 1e-12);
  EXPECT_EQ(run.summary.energy.max_relative_drift, drift);
  EXPECT_EQ(run.summary.max_holonomic_residual, holonomic);
  EXPECT_EQ(run.summary.max_nonholonomic_residual, contact_velocity);
  // The samples solve theta_B and the dependent rates from the other unknowns
  // (state_from_independent); IDA's own states at its steps hold Phi = 0 and G u = 0 to its
  // Newton tolerance, a tenth of rtol |y| + atol (docs/nonlinear-model.md): below atol
  // 1e-12 m (measured 2e-13 m) and below rtol 1e-10 times the speed scale 4.6 m/s (measured
  // 1.5e-10 m/s).
  EXPECT_LT(run.summary.max_integrator_holonomic_residual, 1e-12);
  EXPECT_LT(run.summary.max_integrator_nonholonomic_residual, 1e-10 * 4.6);
  std::printf(
      "section 8 run: max relative energy drift %.3e, max |Phi| %.3e m, max contact "
      "velocity %.3e m/s (IDA's states at its steps: %.3e m, %.3e m/s), %ld steps\n",
      drift, holonomic, contact_velocity, run.summary.max_integrator_holonomic_residual,
      run.summary.max_integrator_nonholonomic_residual, run.summary.steps);
}

TEST(SimulationSection8, ForwardSpeedRisesByThePapersSpeedUp) {
  const validation::PaperSection8 reference = test::section8_reference();
  const SimulationResult& run = section8_run();
  const double speed_up = run.trajectory.back().v - run.trajectory.front().v;
  // The paper prints "about 0.022 m/s" (two digits, read off Figure 4 while v still
  // oscillates at t = 5 s): one unit of the last printed digit. Energy balance gives the
  // settled value: the lateral energy 10.10 J over the forward inertia
  // mT + IRyy/rR^2 + IFyy/rF^2 = 97.62 kg at 4.6 m/s is 0.0225 m/s.
  EXPECT_NEAR(speed_up, reference.speed_up, 1e-3);
  std::printf("speed-up at t = 5 s: %.6f m/s (paper: about %.3f)\n", speed_up, reference.speed_up);
}

TEST(SimulationSection8, LeanPeriodIsThePapers) {
  const validation::PaperSection8 reference = test::section8_reference();
  const double period = validation::lean_rate_period(section8_run().trajectory, 0.0);
  // "approximately T_0 = 1.60 s", read off Figure 4's roll rate: half a unit of the last
  // printed digit; this separates the nonlinear 1.60 from the linearized 1.622 the paper
  // contrasts it with.
  EXPECT_NEAR(period, reference.period, 5e-3);
  std::printf("lean period of the section 8 run: %.6f s (paper: %.2f s)\n", period, reference.period);
}

TEST(SimulationSection8, SmallAmplitudePeriodIsTheLinearWeavePeriod) {
  const validation::PaperSection8 reference = test::section8_reference();
  SimulationOptions options = test::section8_options();
  options.initial.phi_dot /= 10.0;  // required: "the initial roll rate ten times smaller"
  const SimulationResult run = simulate(options);
  ASSERT_EQ(run.summary.status, SimulationStatus::completed) << run.summary.message;
  // Prony's method (support header) on every 5th sample, 0.05 s apart: the wider spacing
  // moves the roots exp(lambda h) apart and conditions the fit better, with still 32
  // samples per weave period.
  const double period = 2.0 * std::numbers::pi / test::prony_weave_frequency(run.trajectory, 5);

  const BicycleParameters p = benchmark_bicycle().values;
  const EigenAnalysis linear = eigen_analysis(linear_model(p), reference.v, p.g);
  const auto weave = std::find_if(linear.pairs.begin(), linear.pairs.end(),
                                  [](const Eigenpair& e) { return e.mode == Mode::weave && e.value.imag() > 0.0; });
  ASSERT_NE(weave, linear.pairs.end());
  const double linear_period = 2.0 * std::numbers::pi / weave->value.imag();
  // The linear period is the paper's 1.622 s to its printed digits.
  EXPECT_NEAR(linear_period, reference.linearized_period, 5e-4);
  // Required: "matches 2 pi / Im(lambda_weave(4.6)) to 4 digits": half a unit of the fourth
  // significant digit. The finite-amplitude shift is quadratic in the amplitude: 1.622 - 1.60
  // at phi_dot = 0.5 becomes about 2e-4 s here.
  EXPECT_NEAR(period, linear_period, 5e-4);
  std::printf("lean period at phi_dot(0) = %.3f: %.6f s, linear weave 2 pi / Im = %.6f s\n", options.initial.phi_dot,
              period, linear_period);
}

}  // namespace
}  // namespace whipple
