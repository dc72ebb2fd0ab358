// The explicit path (DOP853 on the ODE in independent coordinates) checked against
// IDA on the index-1 DAE, the integrator of record: the same equations integrated two ways
// must agree within the error their tolerances allow, on the section 8 run and on seeded
// random starts over the admissible range, with the same events at the same times and the
// same limits on energy drift and constraint residuals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_simulation_support.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/simulation/random_starts.hpp"

namespace whipple {
namespace {

/// The largest |a - b| over the eight coordinates and eight rates of two samples, in units
/// of the error bound the tolerances set for each: rtol |b| + atol.
double gap_in_tolerances(const TrajectorySample& a, const TrajectorySample& b, double rtol, double atol) {
  double gap = 0.0;
  for (int i = 0; i < kCoordinateCount; ++i) {
    gap = std::max(gap, std::abs(a.q[i] - b.q[i]) / (rtol * std::abs(b.q[i]) + atol));
    gap = std::max(gap, std::abs(a.u[i] - b.u[i]) / (rtol * std::abs(b.u[i]) + atol));
  }
  return gap;
}

double largest_difference(const TrajectorySample& a, const TrajectorySample& b) {
  return std::max((a.q - b.q).cwiseAbs().maxCoeff(), (a.u - b.u).cwiseAbs().maxCoeff());
}

SimulationResult run(SimulationOptions options, Integrator integrator) {
  options.integrator = integrator;
  return simulate(options);
}

TEST(ErkAgainstIda, Section8RunAgreesWithATightReference) {
  SimulationOptions tight = test::section8_options();
  tight.rtol = 1e-13;
  tight.atol = 1e-15;
  const SimulationResult reference = run(tight, Integrator::erk);
  const SimulationResult ida_tight = [&] {
    SimulationOptions options = test::section8_options();
    options.rtol = 1e-12;
    options.atol = 1e-14;
    return run(options, Integrator::ida);
  }();
  const SimulationResult erk = run(test::section8_options(), Integrator::erk);
  const SimulationResult ida = run(test::section8_options(), Integrator::ida);
  for (const SimulationResult* r : {&reference, &ida_tight, &erk, &ida})
    ASSERT_EQ(r->summary.status, SimulationStatus::completed) << r->summary.message;
  ASSERT_EQ(erk.trajectory.size(), ida.trajectory.size());

  // The two tight runs, one per integrator, agree to IDA's error at rtol 1e-12 (measured
  // 5.9e-11, on theta_R of about 77 rad): the reference is independent of either method.
  const double references_gap = largest_difference(ida_tight.summary.final, reference.summary.final);
  EXPECT_LT(references_gap, 1e-9);
  // The explicit run at the default tolerances reaches the final state to better than the
  // 3e-10 aimed for (measured 1.1e-11); IDA at the same tolerances to 1.1e-8.
  const double erk_error = largest_difference(erk.summary.final, reference.summary.final);
  const double ida_error = largest_difference(ida.summary.final, reference.summary.final);
  EXPECT_LT(erk_error, 3e-10);
  EXPECT_LT(ida_error, 1e-7);
  // Every sample, from the dense output between the explicit steps, to IDA's accuracy or
  // better (measured 1.5e-9 against IDA's 1.1e-8).
  double erk_samples = 0.0, ida_samples = 0.0;
  for (std::size_t k = 0; k < erk.trajectory.size(); ++k) {
    erk_samples = std::max(erk_samples, largest_difference(erk.trajectory[k], reference.trajectory[k]));
    ida_samples = std::max(ida_samples, largest_difference(ida.trajectory[k], reference.trajectory[k]));
  }
  EXPECT_LT(erk_samples, 1e-8);
  EXPECT_LT(ida_samples, 1e-7);
  // The section 8 run's energy limit (test_simulation_section8) holds for both.
  EXPECT_LT(erk.summary.energy.max_relative_drift, 1e-9);
  EXPECT_LT(ida.summary.energy.max_relative_drift, 1e-9);
  // The explicit state is on the constraints by construction: round-off only.
  EXPECT_LT(erk.summary.max_holonomic_residual, 1e-14);
  EXPECT_LT(erk.summary.max_nonholonomic_residual, 1e-13);
  EXPECT_LT(erk.summary.max_integrator_holonomic_residual, 1e-14);
  EXPECT_LT(erk.summary.max_integrator_nonholonomic_residual, 1e-13);
  std::printf(
      "section 8 final-state error: erk %.2e (%ld steps), ida %.2e (%ld steps); samples: erk %.2e, "
      "ida %.2e; tight references apart by %.2e\n",
      erk_error, erk.summary.steps, ida_error, ida.summary.steps, erk_samples, ida_samples, references_gap);
}

TEST(ErkAgainstIda, IdaSamplesBetweenStepsHoldTheAccuracyOfItsSteps) {
  // A violent start of a seeded grid (a steer of 0.75 rad at 8.3 m/s, steering back at
  // 2.4 rad/s): IDA's interpolant between steps is error-controlled in the differential
  // unknowns only. Its samples, which solve theta_B and the dependent rates from them, are
  // within 1.4e-8 of the explicit path at rtol 1e-13 and keep the energy to 8.2e-10
  // (measured); a projection of the whole interpolant onto the constraints gave 1.7e-7 and
  // 9.2e-9. The limits sit between the two.
  SimulationOptions options;
  options.initial.v = 8.326474613955938;
  options.initial.phi = 0.2832737593920738;
  options.initial.delta = 0.7545248004486733;
  options.initial.phi_dot = 1.0224016820928292;
  options.initial.delta_dot = -2.356990825010299;
  options.duration = 3.0;
  const SimulationResult ida = run(options, Integrator::ida);
  options.rtol = 1e-13;
  options.atol = 1e-15;
  const SimulationResult reference = run(options, Integrator::erk);
  ASSERT_EQ(ida.summary.status, SimulationStatus::completed) << ida.summary.message;
  ASSERT_EQ(reference.trajectory.size(), ida.trajectory.size());
  double samples = 0.0;
  for (std::size_t k = 0; k < ida.trajectory.size(); ++k)
    samples = std::max(samples, largest_difference(ida.trajectory[k], reference.trajectory[k]));
  EXPECT_LT(samples, 5e-8);
  EXPECT_LT(ida.summary.energy.max_relative_drift, 3e-9);
}

TEST(ErkAgainstIda, RandomStartsEndAlikeWithinTheTolerances) {
  constexpr double rtol = 1e-10, atol = 1e-12;  // the defaults
  int compared = 0, refused = 0, fell = 0;
  long split_changes = 0;
  double worst_gap = 0.0, worst_event_gap = 0.0;
  for (const InitialConditions& initial : random_starts(20261215, 120)) {
    SimulationOptions options;
    options.initial = initial;
    options.duration = 3.0;
    SimulationResult ida, erk;
    try {
      ida = run(options, Integrator::ida);
    } catch (const InitialConditionError&) {  // refused starts are refused by both
      EXPECT_THROW(run(options, Integrator::erk), InitialConditionError);
      ++refused;
      continue;
    } catch (const NoConfigurationError&) {
      EXPECT_THROW(run(options, Integrator::erk), NoConfigurationError);
      ++refused;
      continue;
    }
    erk = run(options, Integrator::erk);
    ++compared;
    split_changes += erk.summary.split_changes;
    const SimulationSummary &a = erk.summary, &b = ida.summary;
    ASSERT_EQ(a.status, b.status) << "phi " << initial.phi << " delta " << initial.delta << " v " << initial.v
                                  << ": erk " << a.message << " / ida " << b.message;
    EXPECT_NE(a.status, SimulationStatus::failed) << a.message;
    if (a.status == SimulationStatus::fell) {
      ++fell;
      // The same event, located by each integrator's root finding on its own interpolant.
      EXPECT_EQ(a.message.substr(0, 30), b.message.substr(0, 30));
      worst_event_gap = std::max(worst_event_gap, std::abs(a.t_end - b.t_end));
      // Measured worst 1.9e-9 s: IDA locates its roots on its interpolant, the explicit path
      // on its dense output.
      EXPECT_LT(std::abs(a.t_end - b.t_end), 1e-7) << a.message << " / " << b.message;
    } else {
      const double gap = gap_in_tolerances(a.final, b.final, rtol, atol);
      worst_gap = std::max(worst_gap, gap);
      // The global error of a 3 s run, mostly IDA's, in local error bounds: measured worst
      // 944; a factor 10 above it.
      EXPECT_LT(gap, 1e4) << "phi " << initial.phi << " delta " << initial.delta << " v " << initial.v;
    }
    // The robustness grid's limits for the IDA path (test_simulation_robustness) hold here too.
    EXPECT_LT(a.energy.max_relative_drift, 1e-6);
    EXPECT_LT(a.max_holonomic_residual, 1e-12);
    EXPECT_LT(a.max_nonholonomic_residual, 1e-10);
  }
  EXPECT_GE(compared, 100);
  std::printf(
      "%d starts compared (%d fell), %d refused; worst final-state gap %.3g tolerance bounds, "
      "worst event-time gap %.2e s; %ld split changes in the explicit runs\n",
      compared, fell, refused, worst_gap, worst_event_gap, split_changes);
}

}  // namespace
}  // namespace whipple
