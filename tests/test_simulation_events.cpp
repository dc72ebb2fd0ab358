// Events the two integrators must agree on (docs/nonlinear-model.md, "Robustness and
// tolerance proportionality"): the five random starts of benchmarks/stress_simulation.cpp
// whose front wheel's normal force dips below zero for a few milliseconds, which the explicit
// path stepped over when it looked at the root functions at its steps' ends only. Both
// integrators at the default tolerances end each at the front lift-off of a tight reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_simulation_support.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

TEST(SimulationEvents, ANormalForceDippingBelowZeroBetweenStepsEndsBothIntegratorsAtTheLiftOff) {
  // The normal force is below zero for 4.5 ms from t = 0.0326 s in the first, from the start's
  // 0.32 N within the explicit path's first step in the second.
  const InitialConditions starts[] = {
      {.phi = -0.24340665867435068,
       .delta = 0.44334445584664439,
       .phi_dot = -1.0554677578064471,
       .delta_dot = -2.9199106686964678,
       .v = 9.0914242227492696},
      {.phi = -0.4523599381641068,
       .delta = -0.30441013046982718,
       .phi_dot = 1.9137837696897604,
       .delta_dot = 2.403787493389971,
       .v = 6.743631973755928},
      {.phi = 0.020783373688266105,
       .delta = -0.78045365545365941,
       .phi_dot = 0.1048274147288093,
       .delta_dot = 1.5444128387225708,
       .v = 5.0814232559342996},
      {.phi = -0.13923696856601508,
       .delta = -0.39946192996903351,
       .phi_dot = 1.4998104411997542,
       .delta_dot = -2.395850408332354,
       .v = 6.6728182346845752},
      {.phi = -0.2314268704502222,
       .delta = 0.67558163110712743,
       .phi_dot = -1.1971951779983052,
       .delta_dot = -2.4863380725358444,
       .v = 2.8012750853094026},
  };
  const SimulationOptions defaults;
  double worst[2] = {0.0, 0.0};
  for (const InitialConditions& start : starts) {
    // The reference: IDA at (1e-12, 1e-14), which looks at its root functions on its
    // interpolant between steps (IDA's rootfinding) and so does not rely on the explicit
    // path's look inside its steps; the explicit path at (1e-13, 1e-15) puts these
    // lift-offs within 6.4e-10 s of it.
    const SimulationResult reference = simulate(test::three_second_run(start, 1e-12, 1e-14, Integrator::ida));
    ASSERT_EQ(reference.summary.fall_event, FallEvent::front_lift_off) << reference.summary.message;
    for (int k = 0; k < 2; ++k) {
      const Integrator integrator = k == 0 ? Integrator::ida : Integrator::erk;
      const SimulationResult run = simulate(test::three_second_run(start, defaults.rtol, defaults.atol, integrator));
      EXPECT_EQ(run.summary.integrator, integrator) << run.summary.note;
      EXPECT_EQ(run.summary.fall_event, FallEvent::front_lift_off)
          << to_string(integrator) << " v " << start.v << ": " << run.summary.message;
      // 1e-7 s: the agreement whipple holds the two integrators' events to at the default
      // tolerances (docs/performance.md, "Robustness of the two integrators"). An event
      // moves by the state's error over the normal force's rate; measured: IDA within
      // 2.9e-8 s, the explicit path within 6.8e-10 s (IDA's global error is the larger:
      // docs/nonlinear-model.md, "Robustness and tolerance proportionality").
      EXPECT_NEAR(run.summary.t_end, reference.summary.t_end, 1e-7) << to_string(integrator) << " v " << start.v;
      worst[k] = std::max(worst[k], std::abs(run.summary.t_end - reference.summary.t_end));
    }
  }
  std::printf("front lift-offs against the reference: ida within %.1e s, erk within %.1e s\n", worst[0], worst[1]);
}

}  // namespace
}  // namespace whipple
