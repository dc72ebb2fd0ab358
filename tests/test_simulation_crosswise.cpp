// The rate split re-picked as the motion needs it (docs/nonlinear-model.md, "The split of the
// rates"): two starts whose steer swings through crosswise (|delta| passing pi/2, where a
// split fixed for a while turns singular) at up to 13.6 and 14.8 rad/s, and a family started
// turning the steer at 5 to 30 rad/s to swing it through crosswise, at the default, loose and
// tight tolerances:
// IDA never fails, and both integrators end each run by the same event at the same time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "test_simulation_support.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/simulation/initial_conditions.hpp"
#include "whipple/simulation/random_starts.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

/// The first sample whose steer is beyond crosswise, or nullptr.
const TrajectorySample* past_crosswise(const Trajectory& trajectory) {
  const auto past = std::find_if(trajectory.begin(), trajectory.end(), [](const TrajectorySample& s) {
    return std::abs(s.q[kDelta]) > std::numbers::pi / 2;
  });
  return past == trajectory.end() ? nullptr : &*past;
}

TEST(SimulationCrosswise, ASteerSwingingThroughCrosswiseEndsAtTheFrontLiftOffOfTheExplicitPath) {
  // Between 0.40 and 0.49 s the steer swings from -0.80 to -1.77 rad at up to 13.6 rad/s.
  const InitialConditions start{.phi = -0.37909711300730636,
                                .delta = 0.046801466234400735,
                                .phi_dot = 0.10012285635276985,
                                .delta_dot = -2.556935082556921,
                                .v = 1.693236584281291};
  const SimulationOptions defaults;
  const SimulationResult ida = simulate(test::three_second_run(start, defaults.rtol, defaults.atol, Integrator::ida));
  const SimulationResult erk = simulate(test::three_second_run(start, defaults.rtol, defaults.atol, Integrator::erk));
  ASSERT_EQ(ida.summary.status, SimulationStatus::fell) << ida.summary.message;
  EXPECT_EQ(ida.summary.fall_event, FallEvent::front_lift_off) << ida.summary.message;
  ASSERT_EQ(erk.summary.integrator, Integrator::erk) << erk.summary.note;
  EXPECT_EQ(erk.summary.fall_event, FallEvent::front_lift_off) << erk.summary.message;
  EXPECT_NE(past_crosswise(ida.trajectory), nullptr);
  std::printf("front lift-off: ida %.10f s, erk %.10f s, %ld split changes\n", ida.summary.t_end, erk.summary.t_end,
              ida.summary.split_changes);
  // 1e-7 s: 50 times what the two integrators' events differ by at the default tolerances
  // over the random starts of test_simulation_erk (2e-9 s), room for a motion this fast.
  EXPECT_NEAR(ida.summary.t_end, erk.summary.t_end, 1e-7);
  // The explicit path and IDA at rtol 1e-8, 1e-9, 1e-11 and 1e-12 put the lift-off at
  // 0.4917035 s, to the 1e-7 s of that figure's last digit.
  EXPECT_NEAR(ida.summary.t_end, 0.4917035, 1e-7);
}

TEST(SimulationCrosswise, ASteerSwingingThroughCrosswiseAtTightTolerancesEndsAtTheFrontLiftOff) {
  // A random start of benchmarks/stress_simulation.cpp whose steer reaches -1.77 rad at up to
  // 14.8 rad/s; with the split re-picked at the output times only, IDA failed at t = 0.2496 s
  // (IDA_CONV_FAIL) at these tolerances.
  const InitialConditions start{.phi = -0.2218865233267629,
                                .delta = -0.27875876632664498,
                                .phi_dot = -1.0834459960100844,
                                .delta_dot = -2.7651079049089295,
                                .v = 1.5858176778000102};
  const SimulationResult ida = simulate(test::three_second_run(start, 1e-12, 1e-14, Integrator::ida));
  const SimulationResult erk = simulate(test::three_second_run(start, 1e-12, 1e-14, Integrator::erk));
  ASSERT_EQ(ida.summary.status, SimulationStatus::fell) << ida.summary.message;
  EXPECT_EQ(ida.summary.fall_event, FallEvent::front_lift_off) << ida.summary.message;
  ASSERT_EQ(erk.summary.integrator, Integrator::erk) << erk.summary.note;
  EXPECT_EQ(erk.summary.fall_event, FallEvent::front_lift_off) << erk.summary.message;
  EXPECT_NE(past_crosswise(ida.trajectory), nullptr);
  // 1e-7 s, the bound of the start above; at these tolerances the two integrators' events
  // agree to 3.8e-10 s over the 1,000 random starts of the stress program (measured here:
  // 7.8e-12 s).
  EXPECT_NEAR(ida.summary.t_end, erk.summary.t_end, 1e-7);
}

TEST(SimulationCrosswise, StartsSwingingThroughCrosswiseNeverFailAndBothIntegratorsEndAlike) {
  struct Tolerances {
    double rtol, atol, event_time;
    bool explicit_reference;  ///< events against the explicit path at the default tolerances
  };
  // The events within 1e-7 s at the default and tight tolerances, as for the start above. At
  // rtol 1e-6 IDA's against the explicit path's at the default tolerances, within 1e-4 s:
  // IDA's global error there is 2.3e-5 in the section 8 run's final state (README, work
  // precision), and an event moves by the state's error over the event function's rate. The
  // explicit path's own steps at rtol 1e-6 (0.02 s) are longer than a normal force's dip below
  // zero of 2 ms, which it finds only where its states at that tolerance put the dip
  // (docs/nonlinear-model.md), so at that tolerance it is held to finishing without a failure.
  const Tolerances pairs[] = {{1e-10, 1e-12, 1e-7, false}, {1e-6, 1e-8, 1e-4, true}, {1e-12, 1e-14, 1e-7, false}};
  const SimulationOptions defaults;
  int starts = 0, refused = 0, crossed = 0;
  long split_changes = 0;
  int restarted = 0;
  double slowest = INFINITY, fastest = 0.0;  // |steer rate| at the first sample past crosswise
  double worst[3] = {0.0, 0.0, 0.0};
  for (const InitialConditions& start : crosswise_starts(20261224, 100)) {
    ++starts;
    SimulationResult reference;
    try {
      reference = simulate(test::three_second_run(start, defaults.rtol, defaults.atol, Integrator::erk));
    } catch (const InitialConditionError&) {  // a wheel would leave the ground at t = 0
      ++refused;
      continue;
    }
    if (const TrajectorySample* past = past_crosswise(reference.trajectory); past != nullptr) {
      slowest = std::min(slowest, std::abs(past->u[kDelta]));
      fastest = std::max(fastest, std::abs(past->u[kDelta]));
      crossed += std::abs(past->u[kDelta]) >= 5.0 ? 1 : 0;
    }
    for (int p = 0; p < 3; ++p) {
      const auto [rtol, atol, event_time, explicit_reference] = pairs[p];
      const SimulationResult ida = simulate(test::three_second_run(start, rtol, atol, Integrator::ida));
      const SimulationResult erk = simulate(test::three_second_run(start, rtol, atol, Integrator::erk));
      char text[200];
      std::snprintf(text, sizeof text, "v %.17g phi %.17g delta %.17g phi_dot %.17g delta_dot %.17g rtol %.0e", start.v,
                    start.phi, start.delta, start.phi_dot, start.delta_dot, rtol);
      EXPECT_NE(ida.summary.status, SimulationStatus::failed) << text << ": " << ida.summary.message;
      EXPECT_NE(erk.summary.status, SimulationStatus::failed) << text << ": " << erk.summary.message;
      EXPECT_EQ(erk.summary.integrator, Integrator::erk) << text << ": " << erk.summary.note;
      const SimulationSummary& other = explicit_reference ? reference.summary : erk.summary;
      EXPECT_EQ(ida.summary.status, other.status) << text;
      EXPECT_EQ(ida.summary.fall_event, other.fall_event) << text;
      worst[p] = std::max(worst[p], std::abs(ida.summary.t_end - other.t_end));
      EXPECT_NEAR(ida.summary.t_end, other.t_end, event_time) << text;
      split_changes += ida.summary.split_changes;
      restarted += ida.summary.note.empty() ? 0 : 1;  // IDA started again after a failed step
    }
  }
  std::printf(
      "%d starts, %d refused, through crosswise at %.1f to %.1f rad/s, %d of them at 5 rad/s or faster; "
      "%ld split changes of IDA, %d runs restarted; largest event time difference %.1e s (default), %.1e s (1e-6), "
      "%.1e s (1e-12)\n",
      starts, refused, slowest, fastest, crossed, split_changes, restarted, worst[0], worst[1], worst[2]);
  EXPECT_GE(crossed, 20);
}

}  // namespace
}  // namespace whipple
