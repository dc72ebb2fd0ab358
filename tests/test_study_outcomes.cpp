// The outcome rules and the boundary search on hand-made starts of the benchmark bicycle
// (self-stable between v_w = 4.292 and v_c = 6.024 m/s, Table 2(a); v_d = 0.684 m/s). The
// rules' predictions are checked against continued runs in tests/test_study_fate.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/simulation/simulation.hpp"
#include "whipple/study/outcome.hpp"
#include "whipple/study/study_runs.hpp"

namespace whipple::study {
namespace {

/// One run on the benchmark bicycle from `start`, the studies' default integration and
/// maximum duration (60 s).
StudyDescription one_start(const InitialConditions& start) {
  StudyDescription description;
  description.bicycles = {benchmark_bicycle()};
  description.start = start;
  description.grid = {{StartQuantity::speed, {start.v}}};
  return description;
}

RunRecord run_from(const InitialConditions& start, double max_duration = 60.0) {
  StudyDescription description = one_start(start);
  description.max_duration = max_duration;
  return simulate_run(description, 0);
}

/// The lean-rate boundary at one speed, scanned on [0, 4] in steps of 0.1 rad/s, bisected to 1e-3.
BoundaryRecord boundary_at(double v, double max_duration = 60.0) {
  StudyDescription description = one_start({.v = v});
  description.grid.clear();
  description.max_duration = max_duration;
  description.boundary = BoundarySearch{StartQuantity::lean_rate, {v}, 4.0, 1e-3, 40};
  return search_boundary(description, 0);
}

TEST(StudyOutcome, UprightStartInsideTheSelfStableRangeIsRecoveredAtOnce) {
  const RunRecord run = run_from({.v = 4.6});
  EXPECT_EQ(run.outcome, Outcome::recovered) << run.message;
  ASSERT_TRUE(run.decided_time.has_value());
  EXPECT_EQ(*run.decided_time, 0.0);  // the upright start is an equilibrium the linear model calls stable
  EXPECT_EQ(run.final_speed, 4.6);    // no push, no energy to move into the speed
  EXPECT_FALSE(run.fall_time.has_value());
}

TEST(StudyOutcome, PushInsideTheSelfStableRangeRecoversWhateverTheMaximumDuration) {
  // 0.5 rad/s at 5 m/s is decided recovered at 3.46 s: any maximum duration past that gives
  // the same row (the runs are the same up to the decision), a shorter one leaves it undecided.
  const RunRecord reference = run_from({.phi_dot = 0.5, .v = 5.0});
  ASSERT_EQ(reference.outcome, Outcome::recovered) << reference.message;
  ASSERT_TRUE(reference.decided_time.has_value());
  EXPECT_GT(*reference.decided_time, 1.0);
  EXPECT_LT(*reference.decided_time, 10.0);
  for (double max_duration : {*reference.decided_time + 0.5, 20.0, 120.0}) {
    const RunRecord run = run_from({.phi_dot = 0.5, .v = 5.0}, max_duration);
    EXPECT_EQ(run.outcome, Outcome::recovered) << max_duration;
    EXPECT_EQ(run.decided_time, reference.decided_time) << max_duration;
    EXPECT_EQ(run.final_speed, reference.final_speed) << max_duration;
  }
  EXPECT_EQ(run_from({.phi_dot = 0.5, .v = 5.0}, 1.0).outcome, Outcome::undecided);
}

TEST(StudyOutcome, PushesBelowTheWeaveSpeedTopple) {
  const RunRecord slow_push = run_from({.phi_dot = 0.1, .v = 0.5});  // below v_d = 0.684 m/s
  EXPECT_EQ(slow_push.outcome, Outcome::fell) << slow_push.message;
  ASSERT_TRUE(slow_push.fall_time.has_value());
  EXPECT_NEAR(slow_push.max_abs_lean, 1.2, 1e-6);  // the fall limit, located by root finding

  const RunRecord hard_push = run_from({.phi_dot = 0.5, .v = 0.5});
  EXPECT_EQ(hard_push.outcome, Outcome::lifted) << hard_push.message;  // the rear wheel, at 0.81 s
  ASSERT_TRUE(hard_push.fall_time.has_value());
  EXPECT_LT(hard_push.max_abs_lean, 1.2);
}

TEST(StudyOutcome, RefusedStartIsARowNotAnError) {
  const RunRecord run = run_from({.delta = 1.6, .v = 4.6});  // the front wheel crosswise
  EXPECT_EQ(run.outcome, Outcome::refused);
  EXPECT_FALSE(run.message.empty());
}

TEST(StudyOutcome, SmallPushAboveTheCapsizeSpeedCapsizes) {
  // Decided from the linear model near upright; tests/test_study_fate.cpp continues it to the fall.
  const RunRecord run = run_from({.phi_dot = 0.1, .v = 7.0});
  EXPECT_EQ(run.outcome, Outcome::capsizes) << run.message;
  EXPECT_LT(run.end_time, 5.0);
}

TEST(StudyBoundary, AtFiveMetresPerSecondTheBoundaryIsTheLiftOffWhateverTheMaximumDuration) {
  const BoundaryRecord at_T = boundary_at(5.0, 30.0);
  const BoundaryRecord at_2T = boundary_at(5.0, 60.0);
  for (const BoundaryRecord& b : {at_T, at_2T}) {
    ASSERT_TRUE(b.recovers.has_value());
    ASSERT_TRUE(b.does_not_recover.has_value());
    EXPECT_TRUE(b.converged);
    EXPECT_EQ(b.edges.size(), 1u);  // one interval of recovering pushes, from 0
    EXPECT_LE(*b.does_not_recover - *b.recovers, 1e-3);
    EXPECT_EQ(b.outcome_above, Outcome::lifted);  // the largest push is limited by a wheel lifting
  }
  // Both maximum durations give the same boundary to the bisection's tolerance (2.671 rad/s).
  EXPECT_NEAR(*at_T.recovers, *at_2T.recovers, 1e-3);
  EXPECT_GT(*at_T.recovers, 2.6);
  // The two ends checked by runs of their own.
  EXPECT_EQ(run_from({.phi_dot = *at_T.recovers, .v = 5.0}).outcome, Outcome::recovered);
  EXPECT_NE(run_from({.phi_dot = *at_T.does_not_recover, .v = 5.0}).outcome, Outcome::recovered);
}

TEST(StudyBoundary, AboveTheCapsizeSpeedAndWellBelowTheWeaveSpeedNoPushRecovers) {
  for (double v : {7.0, 3.5}) {
    const BoundaryRecord b = boundary_at(v);
    EXPECT_FALSE(b.recovers.has_value()) << v;
    EXPECT_TRUE(b.edges.empty()) << v;
  }
  for (double push = 0.1; push <= 3.3 + 1e-9; push += 0.1) {
    const RunRecord run = run_from({.phi_dot = push, .v = 3.5});
    EXPECT_NE(run.outcome, Outcome::recovered) << push;
    EXPECT_NE(run.outcome, Outcome::failed) << push << ": " << run.message;
  }
}

TEST(StudyBoundary, AtFourMetresPerSecondTheRecoveringPushesNearTwoAreAnIntervalOfTheirOwn) {
  // Below v_w the upright bicycle does not recover, yet pushes near 2 rad/s do: their energy
  // raises the speed past v_w. Larger ones lift a wheel.
  const BoundaryRecord b = boundary_at(4.0);
  ASSERT_EQ(b.edges.size(), 2u);
  const BoundaryEdge& rise = b.edges[0];
  const BoundaryEdge& fall = b.edges[1];
  EXPECT_NE(rise.at_low, Outcome::recovered);
  EXPECT_EQ(rise.at_high, Outcome::recovered);
  EXPECT_EQ(fall.at_low, Outcome::recovered);
  EXPECT_NE(fall.at_high, Outcome::recovered);
  EXPECT_LT(rise.high, 2.0);
  EXPECT_GT(fall.low, 2.0);
  EXPECT_EQ(b.recovers, fall.low);
  EXPECT_EQ(fall.at_high, Outcome::lifted);
  // The lower edge meets runs that take the longer to decide the closer they start to it: at
  // 60, 120 and 240 s it lies at 1.786, 1.750 and 1.730 rad/s, and the row says so.
  EXPECT_FALSE(b.converged);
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
