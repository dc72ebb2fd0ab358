// A steady turn started in the simulator with its steer torque: a stable one stays, an
// unstable one leaves at the rate of its unstable eigenvalue (the linearization about the
// turn, turn_stability.hpp, against the nonlinear integration).
#include <gtest/gtest.h>

#include <cmath>

#include "nonlinear_bicycles.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/simulation/simulation.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

SimulationOptions started_on(const SteadyTurn& turn, double duration, double lean_offset = 0.0) {
  SimulationOptions options;
  options.initial = {.phi = turn.phi + lean_offset, .delta = turn.delta, .phi_dot = 0.0, .delta_dot = 0.0, .v = turn.v};
  options.duration = duration;
  const double T = turn.T_delta;
  options.T_delta = [T](double, const Vector8<double>&, const Vector8<double>&) { return T; };
  return options;
}

TEST(TurnSimulation, AStableTurnStaysOnItsLeanAndSteer) {
  // At 5 m/s (inside the self-stable speed range) with a lean of 0.1 rad: the turn near
  // upright, which needs -0.087 N m of steer torque.
  const TurnSearch found = find_turns(test::benchmark_model(), TurnRequest{0.1, std::nullopt, 5.0, std::nullopt});
  const SteadyTurn* turn = nullptr;
  for (const SteadyTurn& t : found.turns) {
    if (std::abs(t.delta) < 0.2) turn = &t;
  }
  ASSERT_NE(turn, nullptr);
  ASSERT_TRUE(turn->stability.stable);
  const SimulationResult run = simulate(started_on(*turn, 5.0));
  ASSERT_EQ(run.summary.status, SimulationStatus::completed);
  // The start holds the turn to rounding and the integration's local errors (rtol 1e-10 of
  // angles of 0.1 rad, 1e-11 rad) decay on a stable turn. 1e-8 rad is the bound asked of a
  // stable turn over 5 s; measured: 1.3e-12.
  for (const TrajectorySample& s : run.trajectory) {
    EXPECT_NEAR(s.q[kPhi], turn->phi, 1e-8) << "t = " << s.t;
    EXPECT_NEAR(s.q[kDelta], turn->delta, 1e-8) << "t = " << s.t;
  }
  EXPECT_NEAR(run.summary.final.v, turn->v, 1e-8);  // m/s, as the angles (measured: 7e-13)
}

TEST(TurnSimulation, AnUnstableTurnLeavesAtTheRateOfItsUnstableEigenvalue) {
  // The hands-free turn at lean 0.1 rad near steer 1 rad (0.9 m/s): one real eigenvalue of
  // about +3.7 1/s, the others with real parts below -2 1/s.
  const TurnSearch found = find_turns(test::benchmark_model(), TurnRequest{0.1, std::nullopt, std::nullopt, 0.0});
  const SteadyTurn* turn = nullptr;
  for (const SteadyTurn& t : found.turns) {
    if (std::abs(t.delta - 1.0) < 0.1) turn = &t;
  }
  ASSERT_NE(turn, nullptr);
  ASSERT_FALSE(turn->stability.stable);
  const double lambda = turn->stability.eigenvalues[0].real();
  ASSERT_EQ(turn->stability.eigenvalues[0].imag(), 0.0);
  ASSERT_LT(turn->stability.eigenvalues[1].real(), -2.0);

  // A lean 1e-9 rad off the turn: the lean rate (which the neutral shift to a neighbouring
  // turn does not carry) grows as exp(lambda t) once the stable modes have decayed; by
  // t = 4 s it is about 1e-3 of the turn's size, still linear.
  const SimulationResult run = simulate(started_on(*turn, 4.0, 1e-9));
  ASSERT_EQ(run.summary.status, SimulationStatus::completed);
  const auto lean_rate_at = [&](double t) {
    for (const TrajectorySample& s : run.trajectory) {
      if (std::abs(s.t - t) < 1e-9) return s.u[kPhi];
    }
    ADD_FAILURE() << "no sample at t = " << t;
    return std::nan("");
  };
  const double rate = std::log(lean_rate_at(4.0) / lean_rate_at(2.0)) / 2.0;
  // 1e-3 relative: the decayed modes' share at t = 2 s (exp(-(3.7 + 2) 2) ~ 1e-5) and the
  // nonlinear terms at amplitudes up to 1e-3 of the turn's (measured: 2.5e-4).
  EXPECT_NEAR(rate, lambda, 1e-3 * lambda);
}

}  // namespace
}  // namespace whipple
