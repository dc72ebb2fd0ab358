// The outcome rules and the boundary search on hand-made starts of the benchmark bicycle
// (self-stable between v_w = 4.292 and v_c = 6.024 m/s, Table 2(a); v_d = 0.684 m/s).
#include <gtest/gtest.h>

#include <cmath>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/nonlinear/simulation.hpp"
#include "whipple/study/outcome.hpp"
#include "whipple/study/study_runs.hpp"

namespace whipple::study {
namespace {

/// One run on the benchmark bicycle from `start`, 10 s, the studies' default integration.
StudyDescription one_start(const InitialConditions& start) {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle()};
  description.start = start;
  description.grid = {{StartQuantity::speed, {start.v}}};
  return description;
}

RunRecord run_from(const InitialConditions& start) { return simulate_run(one_start(start), 0); }

/// The energy of upright straight running at speed v: potential P0 plus T1 v^2, T1 the
/// kinetic energy at 1 m/s (kinetic energy is quadratic in the rates).
struct UprightEnergy {
  double P0{}, T1{};
};

UprightEnergy upright_energy() {
  SimulationOptions options;
  options.initial = {.v = 1.0};
  options.duration = 0.01;
  const SimulationSummary summary = simulate(options).summary;
  return {summary.initial.potential, summary.initial.kinetic};
}

TEST(StudyOutcome, UprightStartWithoutPushStaysUprightAtItsSpeed) {
  const RunRecord run = run_from({.v = 4.6});
  EXPECT_EQ(run.outcome, Outcome::upright) << run.message;
  ASSERT_TRUE(run.settling_time.has_value());
  EXPECT_EQ(*run.settling_time, 0.0);  // the upright start is an equilibrium: no sample leaves it
  // Straight upright running keeps its speed to rounding: 1e-12 m/s (measured 0).
  EXPECT_NEAR(run.final_speed, 4.6, 1e-12);
  EXPECT_FALSE(run.fall_time.has_value());
}

TEST(StudyOutcome, SmallPushInsideTheSelfStableRangeDecaysToUprightAtTheSpeedEnergyGives) {
  const InitialConditions start{.phi_dot = 0.5, .v = 5.0};
  const RunRecord run = run_from(start);
  ASSERT_EQ(run.outcome, Outcome::upright) << run.message;
  ASSERT_TRUE(run.settling_time.has_value());
  EXPECT_GT(*run.settling_time, 0.0);
  EXPECT_LE(*run.settling_time, 10.0 - 1.0);  // held for the rules' hold of 1 s

  // Energy conservation: the push's kinetic energy goes into forward speed.
  SimulationOptions options;
  options.initial = start;
  options.duration = 0.01;
  const double E0 = simulate(options).summary.initial.total;
  const UprightEnergy upright = upright_energy();
  const double v_energy = std::sqrt((E0 - upright.P0) / upright.T1);
  EXPECT_GT(v_energy - start.v, 0.01);  // the push is visible in the speed (0.0207 m/s)
  // What the thresholds leave of the lateral motion (|phi|, |delta| < 0.01 rad, rates
  // < 0.01 rad/s) holds well under 0.05 J of the ~1,300 J: 1e-4 m/s covers it (measured 6e-6).
  EXPECT_NEAR(run.final_speed, v_energy, 1e-4);
}

/// A fall: past the lean limit, or a wheel's normal force negative, which is how the
/// toppling Whipple bicycle usually leaves its upright motion (the wheel on the high side
/// lifts before |phi| reaches the limit).
bool fell(const RunRecord& run) { return run.outcome == Outcome::fell || run.outcome == Outcome::lifted; }

TEST(StudyOutcome, PushBelowTheWeaveSpeedFalls) {
  const RunRecord slow_push = run_from({.phi_dot = 0.1, .v = 0.5});  // below v_d = 0.684 m/s
  EXPECT_EQ(slow_push.outcome, Outcome::fell) << slow_push.message;
  ASSERT_TRUE(slow_push.fall_time.has_value());
  EXPECT_GT(*slow_push.fall_time, 0.0);
  EXPECT_LT(*slow_push.fall_time, 10.0);
  EXPECT_NEAR(slow_push.max_abs_lean, 1.2, 1e-6);  // the fall limit, located by root finding

  const RunRecord hard_push = run_from({.phi_dot = 0.5, .v = 0.5});
  EXPECT_EQ(hard_push.outcome, Outcome::lifted) << hard_push.message;  // the rear wheel, at 0.81 s
  ASSERT_TRUE(hard_push.fall_time.has_value());
  EXPECT_LT(hard_push.max_abs_lean, 1.2);
}

TEST(StudyOutcome, VeryLargePushFallsAtEverySpeed) {
  for (double v : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0}) {
    const RunRecord run = run_from({.phi = 1.0, .v = v});  // pushed to a lean of 1 rad
    EXPECT_TRUE(fell(run)) << "v = " << v << ": " << to_string(run.outcome) << " (" << run.message << ")";
  }
}

TEST(StudyOutcome, LargestLeanRatePushRecoversAtNoSpeed) {
  // 3 rad/s is near the largest lean-rate push the wheels stay on the ground for at t = 0
  // (at 4 rad/s the rear normal force starts at -229 N: refused). Above about 6 m/s the
  // bicycle does not fall from it within 10 s: it ends in a turn at a lean of about 0.65 rad.
  for (double v : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0}) {
    const RunRecord run = run_from({.phi_dot = 3.0, .v = v});
    EXPECT_NE(run.outcome, Outcome::upright) << "v = " << v << ": " << run.message;
    EXPECT_NE(run.outcome, Outcome::refused) << "v = " << v << ": " << run.message;
    EXPECT_NE(run.outcome, Outcome::failed) << "v = " << v << ": " << run.message;
  }
}

TEST(StudyOutcome, RefusedStartIsARowNotAnError) {
  const RunRecord run = run_from({.delta = 1.6, .v = 4.6});  // the front wheel crosswise
  EXPECT_EQ(run.outcome, Outcome::refused);
  EXPECT_FALSE(run.message.empty());
}

TEST(StudyBoundary, BracketsTheRecoverablePushInsideTheSelfStableRange) {
  StudyDescription description = one_start({.v = 5.0});
  description.grid.clear();
  description.boundary = BoundarySearch{StartQuantity::lean_rate, {5.0}, 4.0, 1e-2};
  const BoundaryRecord boundary = search_boundary(description, 0);
  ASSERT_TRUE(boundary.recovers.has_value());
  ASSERT_TRUE(boundary.does_not_recover.has_value());
  EXPECT_GT(*boundary.recovers, 0.5);  // the push of the test above recovers
  EXPECT_LE(*boundary.does_not_recover - *boundary.recovers, 1e-2);
  EXPECT_NE(boundary.outcome_above, Outcome::upright);

  // The two ends checked by runs of their own.
  EXPECT_EQ(run_from({.phi_dot = *boundary.recovers, .v = 5.0}).outcome, Outcome::upright);
  EXPECT_NE(run_from({.phi_dot = *boundary.does_not_recover, .v = 5.0}).outcome, Outcome::upright);
}

TEST(StudyRuns, GridOrderHasTheLastAxisFastestAndTheBicycleSlowest) {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle(), simplified_benchmark_bicycle()};
  description.grid = {{StartQuantity::speed, {3.0, 4.0}}, {StartQuantity::lean, {0.0, 0.1, 0.2}}};
  ASSERT_EQ(description.run_count(), 12);
  const RunStart r4 = run_start(description, 4);  // bicycle 0, speed 4, lean 0.1
  EXPECT_EQ(r4.bicycle, 0u);
  EXPECT_EQ(r4.initial.v, 4.0);
  EXPECT_EQ(r4.initial.phi, 0.1);
  const RunStart r11 = run_start(description, 11);
  EXPECT_EQ(r11.bicycle, 1u);
  EXPECT_EQ(r11.initial.v, 4.0);
  EXPECT_EQ(r11.initial.phi, 0.2);
  EXPECT_NE(run_hash(description, r4), run_hash(description, r11));
}

TEST(StudyRuns, RandomDrawOfARunDependsOnItsIndexAlone) {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle()};
  description.random = RandomSample{7, 1000, {{StartQuantity::speed, 1.0, 9.0}, {StartQuantity::lean_rate, -2.0, 2.0}}};
  const RunStart a = run_start(description, 123);
  description.random->count = 200;  // fewer runs: run 123 is drawn the same
  const RunStart b = run_start(description, 123);
  EXPECT_EQ(a.initial.v, b.initial.v);
  EXPECT_EQ(a.initial.phi_dot, b.initial.phi_dot);
  EXPECT_GE(a.initial.v, 1.0);
  EXPECT_LE(a.initial.v, 9.0);
  EXPECT_NE(run_start(description, 124).initial.v, a.initial.v);
}

}  // namespace
}  // namespace whipple::study
