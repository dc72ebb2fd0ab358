// Robustness of the simulator over seeded random starts drawn from the whole admissible
// range (speed 0.5-10 m/s, lean +-0.6 rad, steer +-0.8 rad, lean rate +-2 rad/s, steer rate
// +-3 rad/s, 3 s each) at the default, loose and tight tolerances: no run may end "failed",
// and every output holds the constraints. Starts that the simulator refuses (no pitch
// solution, a wheel that would leave the ground at once) are counted, not run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "test_simulation_support.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/simulation/initial_conditions.hpp"
#include "whipple/simulation/random_starts.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple {
namespace {

/// The start as `whipple simulate` options, to reproduce a run from a failure message.
std::string command_line(const InitialConditions& i, double rtol, double atol, Integrator integrator) {
  std::ostringstream text;
  text.precision(17);
  text << "whipple simulate --speed " << i.v << " --lean " << i.phi << " --steer " << i.delta << " --lean-rate "
       << i.phi_dot << " --steer-rate " << i.delta_dot << " --duration 3"
       << " --rtol " << rtol << " --atol " << atol << " --integrator " << to_string(integrator);
  return text.str();
}

struct GridOutcome {
  int runs = 0, refused = 0, completed = 0, fell = 0, failed = 0;
  std::vector<long> steps;  ///< per run that was integrated
};

/// Runs `count` random starts (seed `seed`) at (rtol, atol) and checks each run.
GridOutcome run_grid(unsigned seed, int count, double rtol, double atol, double max_energy_drift,
                     Integrator integrator = Integrator::ida) {
  GridOutcome outcome;
  for (const InitialConditions& initial : random_starts(seed, count)) {
    const SimulationOptions options = test::three_second_run(initial, rtol, atol, integrator);
    const std::string start = command_line(options.initial, rtol, atol, integrator);
    ++outcome.runs;
    SimulationResult result;
    try {
      result = simulate(options);
    } catch (const InitialConditionError&) {
      ++outcome.refused;
      continue;
    } catch (const NoConfigurationError&) {
      ++outcome.refused;
      continue;
    }
    const SimulationSummary& s = result.summary;
    outcome.steps.push_back(s.steps);
    if (s.status == SimulationStatus::failed) ++outcome.failed;
    if (s.status == SimulationStatus::fell) ++outcome.fell;
    if (s.status == SimulationStatus::completed) ++outcome.completed;
    EXPECT_NE(s.status, SimulationStatus::failed) << start << ": " << s.message;
    EXPECT_EQ(s.note, "") << start;  // the explicit path ran by itself, no repeat by IDA
    // The outputs solve theta_B and the dependent rates from the other unknowns
    // (state_from_independent): rounding of terms of order 1 m and 10 m/s, far below the
    // required 1e-12.
    EXPECT_LT(s.max_holonomic_residual, 1e-12) << start;
    EXPECT_LT(s.max_nonholonomic_residual, 1e-12) << start;
    if (s.status == SimulationStatus::completed) {
      EXPECT_LT(s.energy.max_relative_drift, max_energy_drift) << start;
    }
  }
  std::sort(outcome.steps.begin(), outcome.steps.end());
  const long median = outcome.steps.empty() ? 0 : outcome.steps[outcome.steps.size() / 2];
  const long most = outcome.steps.empty() ? 0 : outcome.steps.back();
  std::printf(
      "%s, rtol %.0e atol %.0e: %d starts, %d refused, %d completed, %d fell, %d failed; "
      "steps per run median %ld, max %ld\n",
      to_string(integrator), rtol, atol, outcome.runs, outcome.refused, outcome.completed, outcome.fell, outcome.failed,
      median, most);
  return outcome;
}

TEST(SimulationRobustness, FiveHundredRandomStartsAtTheDefaultTolerances) {
  const SimulationOptions defaults;
  // Energy: the required bound at the default tolerances.
  const GridOutcome outcome = run_grid(20261215, 500, defaults.rtol, defaults.atol, 1e-8);
  EXPECT_EQ(outcome.failed, 0);
  // Refusals are starts that cannot roll (a wheel's normal force negative at t = 0); they
  // must stay the exception over this range, or the range would not be tested.
  EXPECT_LT(outcome.refused, outcome.runs / 5);
}

TEST(SimulationRobustness, FiftyRandomStartsAtLooseTolerances) {
  // Energy: rtol 1e-6 bounds the local error, 3 s of drift stay within 100 rtol.
  const GridOutcome outcome = run_grid(7, 50, 1e-6, 1e-8, 1e-4);
  EXPECT_EQ(outcome.failed, 0);
}

TEST(SimulationRobustness, FiftyRandomStartsAtTightTolerances) {
  // Energy: 1e-8 as at the defaults (tighter tolerances only lower it).
  const GridOutcome outcome = run_grid(8, 50, 1e-12, 1e-14, 1e-8);
  EXPECT_EQ(outcome.failed, 0);
}

TEST(SimulationRobustness, TheExplicitPathOnTheSameStartsAtDefaultLooseAndTightTolerances) {
  // The limits of the IDA grids above, on the same seeds.
  EXPECT_EQ(run_grid(20261215, 500, 1e-10, 1e-12, 1e-8, Integrator::erk).failed, 0);
  EXPECT_EQ(run_grid(7, 50, 1e-6, 1e-8, 1e-4, Integrator::erk).failed, 0);
  EXPECT_EQ(run_grid(8, 50, 1e-12, 1e-14, 1e-8, Integrator::erk).failed, 0);
}

}  // namespace
}  // namespace whipple
