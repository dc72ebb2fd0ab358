// The explicit integrator (whipple/integrators/erk_integrator.hpp) on problems with known solutions: its
// constants against the order conditions, steps and dense output against exact solutions,
// roots, the stop time and the ways a step fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "integrators/dop853_tableau.hpp"
#include "whipple/integrators/erk_integrator.hpp"

namespace whipple {
namespace {

using dop853::a;
using dop853::c;

TEST(Dop853Tableau, MeetsTheQuadratureConditionsOfOrderEight) {
  // Each a row sums to its node, and the weights b (row 12) integrate t^k exactly for k < 8
  // and not for k = 8. Each sum is held to a few roundoffs of the sum of its terms' sizes
  // (some coefficients are near 20 and cancel).
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  auto expect_sum = [&](const double* terms, const double* weights, int count, double expected, const char* what) {
    double sum = 0.0, size = 0.0;
    for (int j = 0; j < count; ++j) sum += terms[j] * weights[j], size += std::abs(terms[j] * weights[j]);
    EXPECT_NEAR(sum, expected, 4.0 * kEpsilon * size) << what;
  };
  const std::vector<double> ones(dop853::kExtendedStages, 1.0);
  for (int i = 1; i < dop853::kExtendedStages; ++i) expect_sum(a[i], ones.data(), i, c[i], "a row");
  for (int k = 0; k < 8; ++k) {
    std::vector<double> c_k(dop853::kStages);
    for (int j = 0; j < dop853::kStages; ++j) c_k[j] = std::pow(c[j], k);
    expect_sum(a[dop853::kStages], c_k.data(), dop853::kStages, 1.0 / (k + 1), "quadrature of t^k, k < 8");
  }
  double ninth = 0.0;  // order 8, not 9
  for (int j = 0; j < dop853::kStages; ++j) ninth += a[dop853::kStages][j] * std::pow(c[j], 8);
  EXPECT_GT(std::abs(ninth - 1.0 / 9), 1e-6);
  // Both error estimators are differences of two solutions' weights: they sum to zero.
  expect_sum(dop853::e5, ones.data(), dop853::kStages, 0.0, "e5");
  expect_sum(dop853::e3, ones.data(), dop853::kStages, 0.0, "e3");
}

/// y'' = -y from (1, 0): y = (cos t, -sin t).
void oscillator(double, const double* y, double* y_dot) {
  y_dot[0] = y[1];
  y_dot[1] = -y[0];
}

ErkSettings settings(double rtol) { return {.rtol = rtol, .atol = {1e-2 * rtol, 1e-2 * rtol}}; }

/// Steps to t_end; the largest error of the steps' ends and of `between` dense outputs in
/// each step against (cos t, -sin t).
struct OscillatorRun {
  double step_error = 0.0, dense_error = 0.0;
  long steps = 0;
};
OscillatorRun run_oscillator(double rtol, double t_end, int between) {
  ErkIntegrator erk(&oscillator, 0.0, {1.0, 0.0}, settings(rtol));
  erk.set_stop_time(t_end);
  OscillatorRun run;
  double t_old = 0.0, y[2];
  while (erk.t() < t_end) {
    EXPECT_EQ(erk.step(), AdvanceOutcome::reached) << erk.failure_message();
    run.step_error =
        std::max({run.step_error, std::abs(erk.y()[0] - std::cos(erk.t())), std::abs(erk.y()[1] + std::sin(erk.t()))});
    for (int j = 1; j < between; ++j) {
      const double t = t_old + (erk.t() - t_old) * j / between;
      erk.interpolate(t, y);
      run.dense_error = std::max({run.dense_error, std::abs(y[0] - std::cos(t)), std::abs(y[1] + std::sin(t))});
    }
    t_old = erk.t();
  }
  EXPECT_EQ(erk.t(), t_end);  // the last step ends exactly at the stop time
  run.steps = erk.steps();
  return run;
}

TEST(ErkIntegrator, ErrorFallsWithTheToleranceAtStepsAndBetweenThem) {
  // Ten periods of the oscillator. The global error of an order-8 method with a local error
  // per step held to rtol grows about linearly with the steps: within 100 rtol over ten
  // periods. The dense output, of order 7, is held to the same bound.
  double previous = 1.0;
  for (const double rtol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    const OscillatorRun run = run_oscillator(rtol, 20.0 * std::numbers::pi, 7);
    EXPECT_LT(run.step_error, 100.0 * rtol) << "rtol " << rtol;
    EXPECT_LT(run.dense_error, 100.0 * rtol) << "rtol " << rtol;
    // Proportionality: two decades of rtol buy at least one and a half of error.
    EXPECT_LT(run.step_error, previous / 30.0) << "rtol " << rtol;
    previous = run.step_error;
    std::printf("rtol %.0e: %ld steps, error at the steps %.2e, between them %.2e\n", rtol, run.steps, run.step_error,
                run.dense_error);
  }
}

TEST(ErkIntegrator, ArenstorfOrbitClosesAfterOnePeriod) {
  // The restricted three-body orbit of Hairer, Norsett, Wanner (Solving ODEs I, Section II.0,
  // (0.1) with the initial values (0.2)): periodic with the period below, the classic test of
  // DOP853. Its sharp swing-bys make the step size vary by three decades. At rtol 1e-12 the
  // orbit closes to 1e-8: the error amplification of its close approaches is about 1e4.
  constexpr double mu = 0.012277471, mu_hat = 1.0 - mu;
  constexpr double period = 17.0652165601579625588917206249;
  auto arenstorf = [](double, const double* y, double* y_dot) {
    const double d1 = std::pow((y[0] + mu) * (y[0] + mu) + y[1] * y[1], 1.5);
    const double d2 = std::pow((y[0] - mu_hat) * (y[0] - mu_hat) + y[1] * y[1], 1.5);
    y_dot[0] = y[2];
    y_dot[1] = y[3];
    y_dot[2] = y[0] + 2.0 * y[3] - mu_hat * (y[0] + mu) / d1 - mu * (y[0] - mu_hat) / d2;
    y_dot[3] = y[1] - 2.0 * y[2] - mu_hat * y[1] / d1 - mu * y[1] / d2;
  };
  const std::vector<double> y0 = {0.994, 0.0, 0.0, -2.00158510637908252240537862224};
  ErkIntegrator erk(arenstorf, 0.0, y0, {.rtol = 1e-12, .atol = std::vector<double>(4, 1e-14)});
  erk.set_stop_time(period);
  while (erk.t() < period) ASSERT_EQ(erk.step(), AdvanceOutcome::reached) << erk.failure_message();
  double gap = 0.0;
  for (int i = 0; i < 4; ++i) gap = std::max(gap, std::abs(erk.y()[i] - y0[i]));
  EXPECT_LT(gap, 1e-8);
  std::printf("Arenstorf orbit at rtol 1e-12: %ld steps, closes to %.2e\n", erk.steps(), gap);
}

TEST(ErkIntegrator, StopsAtTheFirstRootWithItsDirection) {
  // g = (cos t, sin t, 1): cos t falls through 0 at pi/2 first; sin t starts at 0, which is no
  // event at t = 0. The root is on the dense output, to its error (held near rtol) over the
  // slope 1.
  ErkIntegrator erk(&oscillator, 0.0, {1.0, 0.0}, settings(1e-12));
  erk.set_stop_time(10.0);
  erk.set_roots(3, [](double, const double* y, double* g) {
    g[0] = y[0];
    g[1] = -y[1];
    g[2] = 1.0;
  });
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached) outcome = erk.step();
  ASSERT_EQ(outcome, AdvanceOutcome::root) << erk.failure_message();
  EXPECT_NEAR(erk.t(), std::numbers::pi / 2, 1e-11);
  EXPECT_NEAR(erk.y()[0], 0.0, 1e-11);
  EXPECT_EQ(erk.roots_found(), (std::vector<int>{-1, 0, 0}));
  // Going on, the next root is sin t's, falling through 0 at pi.
  outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached) outcome = erk.step();
  ASSERT_EQ(outcome, AdvanceOutcome::root);
  EXPECT_NEAR(erk.t(), std::numbers::pi, 1e-11);
  EXPECT_EQ(erk.roots_found(), (std::vector<int>{0, -1, 0}));
}

TEST(ErkIntegrator, AComponentThatStartsAtZeroIsWatchedFromJustAfterTheStart) {
  // y' = 1 from 0, g = y (y - 5e-5): 0 at the start, negative, then rising through 0 at 5e-5,
  // inside the first step (Hairer's starting step here is 1e-4 or longer).
  ErkIntegrator erk([](double, const double*, double* y_dot) { y_dot[0] = 1.0; }, 0.0, {0.0},
                    {.rtol = 1e-10, .atol = {1e-12}});
  erk.set_stop_time(1.0);
  erk.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] * (y[0] - 5e-5); });
  ASSERT_EQ(erk.step(), AdvanceOutcome::root) << erk.failure_message();
  EXPECT_NEAR(erk.t(), 5e-5, 1e-15);  // a linear solution: the dense output is exact
  EXPECT_EQ(erk.roots_found(), std::vector<int>{1});
}

/// The ends of the steps of `erk` to `t_stop` (no roots set).
std::vector<double> step_ends(ErkIntegrator erk, double t_stop) {
  erk.set_stop_time(t_stop);
  std::vector<double> ends;
  while (erk.t() < t_stop && erk.step() == AdvanceOutcome::reached) ends.push_back(erk.t());
  return ends;
}

/// Whether no time in `times` lies in [lo, hi].
bool none_in(const std::vector<double>& times, double lo, double hi) {
  return std::none_of(times.begin(), times.end(), [&](double t) { return t >= lo && t <= hi; });
}

TEST(ErkIntegrator, ARootFunctionThatDipsBelowZeroInsideTheFirstStepIsFound) {
  // y' = 1 from 0, g = (y - 0.5)^2 - 1e-4: negative on (0.49, 0.51) only, inside one step
  // (the steps of the exact solution grow six-fold); the first step has no curvature of g to
  // go by, so it is always looked inside.
  const auto one = [](double, const double*, double* y_dot) { y_dot[0] = 1.0; };
  const ErkSettings tolerances{.rtol = 1e-10, .atol = {1e-12}};
  ASSERT_TRUE(none_in(step_ends(ErkIntegrator(one, 0.0, {0.0}, tolerances), 10.0), 0.49, 0.51));
  ErkIntegrator erk(one, 0.0, {0.0}, tolerances);
  erk.set_stop_time(10.0);
  erk.set_roots(1, [](double, const double* y, double* g) { g[0] = (y[0] - 0.5) * (y[0] - 0.5) - 1e-4; });
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached) outcome = erk.step();
  ASSERT_EQ(outcome, AdvanceOutcome::root) << erk.failure_message();
  EXPECT_NEAR(erk.t(), 0.49, 1e-14);  // a linear solution: the dense output is exact
  EXPECT_EQ(erk.roots_found(), std::vector<int>{-1});
}

TEST(ErkIntegrator, ARootFunctionThatDipsBelowZeroBetweenTwoLaterStepEndsIsFound) {
  // The oscillator's y_0 = cos t and g = y_0 + 0.9999: negative for 0.028 s about t = pi, a
  // dip between two step ends (steps of 0.1 s and longer at rtol 1e-10), found by the
  // curvature of g over the steps before it. The root pi - acos(0.9999) is on the dense
  // output, whose error (near rtol) over g's slope there (0.014) is about 1e-8 s.
  ASSERT_TRUE(none_in(step_ends(ErkIntegrator(&oscillator, 0.0, {1.0, 0.0}, settings(1e-10)), 10.0),
                      std::numbers::pi - 0.0142, std::numbers::pi + 0.0142));
  ErkIntegrator erk(&oscillator, 0.0, {1.0, 0.0}, settings(1e-10));
  erk.set_stop_time(10.0);
  erk.set_roots(1, [](double, const double* y, double* g) { g[0] = y[0] + 0.9999; });
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached) outcome = erk.step();
  ASSERT_EQ(outcome, AdvanceOutcome::root) << erk.failure_message();
  EXPECT_NEAR(erk.t(), std::numbers::pi - std::acos(0.9999), 1e-7);
  EXPECT_EQ(erk.roots_found(), std::vector<int>{-1});
}

TEST(ErkIntegrator, ARootFunctionThatIsNotFiniteFailsTheStep) {
  ErkIntegrator erk(&oscillator, 0.0, {1.0, 0.0}, settings(1e-8));
  erk.set_stop_time(3.0);
  erk.set_roots(1, [](double t, const double*, double* g) { g[0] = t < 0.5 ? 1.0 : std::nan(""); });
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached) outcome = erk.step();
  EXPECT_EQ(outcome, AdvanceOutcome::failed);
  EXPECT_NE(erk.failure_message().find("root function 0 is nan at t = "), std::string::npos) << erk.failure_message();
}

TEST(ErkIntegrator, ARightHandSideThatThrowsFailsTheStepWithItsMessage) {
  ErkIntegrator erk(
      [](double t, const double* y, double* y_dot) {
        if (t > 0.5) throw std::runtime_error("no state here");
        oscillator(t, y, y_dot);
      },
      0.0, {1.0, 0.0}, settings(1e-8));
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached) outcome = erk.step();
  EXPECT_EQ(outcome, AdvanceOutcome::failed);
  EXPECT_NE(erk.failure_message().find("threw in the step from t = "), std::string::npos) << erk.failure_message();
  EXPECT_NE(erk.failure_message().find("no state here"), std::string::npos);
  // The state is the last accepted step's end, to the tolerances; its stages are gone.
  EXPECT_NEAR(erk.y()[0], std::cos(erk.t()), 1e-9);
  double y[2];
  EXPECT_THROW(erk.interpolate(erk.t(), y), std::exception);
}

TEST(ErkIntegrator, AStateTheRightHandSideRefusesIsTriedAgainWithAShorterStep) {
  // The first three evaluations past t = 0.5 refuse their state, as the model refuses a stage
  // beyond the configurations it can hold: the steps there are retried shorter and the run
  // reaches its end with the accuracy of an undisturbed one (4.7 rtol measured above).
  int refusals = 3;
  ErkIntegrator erk(
      [&](double t, const double* y, double* y_dot) {
        if (t > 0.5 && refusals > 0) {
          --refusals;
          throw RecoverableCallbackError("no state here");
        }
        oscillator(t, y, y_dot);
      },
      0.0, {1.0, 0.0}, settings(1e-10));
  erk.set_stop_time(3.0);
  while (erk.t() < 3.0) ASSERT_EQ(erk.step(), AdvanceOutcome::reached) << erk.failure_message();
  EXPECT_EQ(refusals, 0);
  EXPECT_NEAR(erk.y()[0], std::cos(3.0), 1e-8);
  EXPECT_NEAR(erk.y()[1], -std::sin(3.0), 1e-8);
}

TEST(ErkIntegrator, AStateRefusedAtEveryStepSizeEndsInAFailureNamingIt) {
  // Every state at t >= 1 is refused: the steps shrink towards t = 1 until the step size
  // underflows, and the message says what the right-hand side said.
  ErkIntegrator erk(
      [](double t, const double* y, double* y_dot) {
        if (t >= 1.0) throw RecoverableCallbackError("the wheel left the ground");
        oscillator(t, y, y_dot);
      },
      0.0, {1.0, 0.0}, settings(1e-10));
  erk.set_stop_time(3.0);
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached && erk.steps() < 100000) outcome = erk.step();
  EXPECT_EQ(outcome, AdvanceOutcome::failed);
  EXPECT_LT(erk.t(), 1.0);
  EXPECT_NE(erk.failure_message().find("the step size fell to h = "), std::string::npos) << erk.failure_message();
  EXPECT_NE(erk.failure_message().find("(the last step tried: the wheel left the ground)"), std::string::npos);
  std::printf("%s after %ld steps\n", erk.failure_message().c_str(), erk.steps());
}

TEST(ErkIntegrator, ASolutionThatBlowsUpEndsInAFailureNotALoop) {
  // y' = y^2 from y(0) = 1: y = 1 / (1 - t), infinite at t = 1.
  ErkIntegrator erk([](double, const double* y, double* y_dot) { y_dot[0] = y[0] * y[0]; }, 0.0, {1.0},
                    {.rtol = 1e-10, .atol = {1e-12}});
  erk.set_stop_time(2.0);
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached && erk.steps() < 100000) outcome = erk.step();
  EXPECT_EQ(outcome, AdvanceOutcome::failed);
  // Where the step size underflows: at the pole, to within the tolerances.
  EXPECT_NEAR(erk.t(), 1.0, 1e-9);
  EXPECT_NE(erk.failure_message().find("the step size fell to h = "), std::string::npos) << erk.failure_message();
  std::printf("y' = y^2: %s after %ld steps\n", erk.failure_message().c_str(), erk.steps());
}

TEST(ErkIntegrator, AResetContinuesFromTheNewStateAndForgetsTheLastStep) {
  ErkIntegrator erk(&oscillator, 0.0, {1.0, 0.0}, settings(1e-10));
  ASSERT_EQ(erk.step(), AdvanceOutcome::reached);
  const double t1 = erk.t();
  double y[2];
  EXPECT_NO_THROW(erk.interpolate(0.5 * t1, y));
  EXPECT_THROW(erk.interpolate(2.0 * t1, y), std::exception);
  // The same solution (cos, -sin) shifted by pi: (-cos t1, sin t1) at t1.
  const double shifted[2] = {-erk.y()[0], -erk.y()[1]};
  erk.reset(shifted);
  EXPECT_THROW(erk.interpolate(t1, y), std::exception);
  erk.set_stop_time(3.0);
  while (erk.t() < 3.0) ASSERT_EQ(erk.step(), AdvanceOutcome::reached);
  EXPECT_NEAR(erk.y()[0], -std::cos(3.0), 1e-9);
  EXPECT_NEAR(erk.y()[1], std::sin(3.0), 1e-9);
}

}  // namespace
}  // namespace whipple
