// The fate watch's rules (study/fate.hpp) checked against the simulator's own future: runs
// decided early, continued without the watch to a long end, on the benchmark bicycle
// (self-stable between v_w = 4.292 and v_c = 6.024 m/s, Table 2(a)).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/simulation/simulation.hpp"
#include "whipple/study/fate.hpp"

namespace whipple::study {
namespace {

/// The studies' integration (StudyDescription's defaults: DOP853, rtol 1e-8, atol 1e-10).
SimulationOptions study_options(const InitialConditions& start, double duration) {
  SimulationOptions options;
  options.initial = start;
  options.duration = duration;
  options.integrator = Integrator::erk;
  options.rtol = 1e-8;
  options.atol = 1e-10;
  return options;
}

struct Decided {
  SimulationResult result;
  std::optional<Fate> fate;
  double decided_at{}, final_speed{}, weave_half_amplitude{};
};

/// The run from `start` stopped where the watch decides, up to `max_duration`.
Decided decide(const InitialConditions& start, double max_duration = 60.0) {
  SimulationOptions options = study_options(start, max_duration);
  FateWatch watch(options.bicycle);
  options.stop_when = [&watch](const TrajectorySample& s) { return watch.observe(s); };
  Decided decided{simulate(options), {}, {}, {}};
  decided.fate = watch.fate();
  decided.decided_at = watch.decided_at();
  decided.final_speed = watch.final_speed();
  decided.weave_half_amplitude = watch.weave_half_amplitude();
  return decided;
}

/// The same start without the watch, to `until`.
SimulationResult continued(const InitialConditions& start, double until) {
  return simulate(study_options(start, until));
}

Eigen::Vector4d lateral(const TrajectorySample& s) { return {s.q[kPhi], s.q[kDelta], s.u[kPhi], s.u[kDelta]}; }

/// z = V^-1 x in the modes of the linear model at speed v, and its slowest rate.
struct Modes {
  EigenDecomposition4x4 d;
  double max_real{};
  Eigen::Vector4cd z(const TrajectorySample& s) const { return d.V_inverse * lateral(s).cast<std::complex<double>>(); }
  double norm(const TrajectorySample& s) const { return z(s).norm(); }
  /// |z| over the unstable modes (Re lambda > 0).
  double unstable_norm(const TrajectorySample& s) const {
    const Eigen::Vector4cd modal = z(s);
    double sum = 0.0;
    for (int k = 0; k < 4; ++k)
      if (d.lambda[k].real() > 0.0) sum += std::norm(modal[k]);
    return std::sqrt(sum);
  }
  /// The slowest growth among the unstable modes [1/s].
  double min_unstable_real() const {
    double slowest = INFINITY;
    for (int k = 0; k < 4; ++k)
      if (d.lambda[k].real() > 0.0) slowest = std::min(slowest, d.lambda[k].real());
    return slowest;
  }
};

Modes modes_at(double v) {
  const BicycleParameters p = benchmark_bicycle().values;
  const auto d = eigen_decomposition_4x4(state_matrix(linear_model(p), v, p.g));
  EXPECT_TRUE(d.has_value());
  return {*d, d->lambda.real().maxCoeff()};
}

bool fell(const SimulationResult& r) { return r.summary.status == SimulationStatus::fell; }

TEST(StudyFate, RunsTheLinearRuleDecidesReachThePredictedOutcomeWhenContinued) {
  // Seeded pushes in lean and steer rate at speeds from below v_d to above v_c, the first
  // 50 that the linear rule decides after t = 0 (a start at rest needs no prediction).
  std::mt19937_64 random(20261224);
  // Pushes of every size, 0.001 to 2.5 rad/s, log-uniform, either sign.
  std::uniform_real_distribution<double> speed(1.0, 10.0), exponent(-3.0, std::log10(2.5)), sign(-1.0, 1.0);
  const auto push = [&] { return std::copysign(std::pow(10.0, exponent(random)), sign(random)); };
  int checked = 0, recovered = 0, left = 0;
  for (int draw = 0; draw < 400 && checked < 50; ++draw) {
    const InitialConditions start{.phi_dot = push(), .delta_dot = push(), .v = speed(random)};
    Decided d;
    try {
      d = decide(start);
    } catch (const InputError&) {
      continue;  // a start the model cannot hold
    }
    if (!d.fate || d.decided_at == 0.0) continue;
    const Fate fate = *d.fate;
    if (fate != Fate::recovered && fate != Fate::capsizes && fate != Fate::weave_grows) continue;
    ++checked;
    const TrajectorySample& at = d.result.trajectory.back();
    const Modes modes = modes_at(at.v);
    const double z0 = modes.norm(at), u0 = modes.unstable_norm(at);
    const bool recovers = fate == Fate::recovered;
    // Long enough for the predicted change: 40 s of decay, or three e-folds of the slowest
    // unstable mode (which near v_c grows slowly), at most 400 s.
    const double horizon = recovers ? 40.0 : std::min(400.0, std::max(40.0, 3.0 / modes.min_unstable_real()));
    const SimulationResult future = continued(start, d.decided_at + horizon);
    double z_max = 0.0, z_end = 0.0, u_max = 0.0;
    for (const TrajectorySample& s : future.trajectory) {
      if (s.t < d.decided_at) continue;
      z_end = modes.norm(s);
      z_max = std::max(z_max, z_end);
      u_max = std::max(u_max, modes.unstable_norm(s));
    }
    const std::string what = "start v = " + std::to_string(start.v) + ", phi_dot = " + std::to_string(start.phi_dot) +
                             ", delta_dot = " + std::to_string(start.delta_dot) + ", decided " +
                             std::to_string(d.decided_at) + " s";
    if (recovers) {
      ++recovered;
      EXPECT_FALSE(fell(future)) << what;
      // The rule bounds d|z|/dt by (max Re lambda + eta) |z| < 0: |z| does not grow (5 % for
      // the speed's drift from that of the decision, which the modes here are taken at) ...
      EXPECT_LE(z_max, 1.05 * z0) << what;
      // ... and dies out at least at half the slowest linear rate.
      EXPECT_LE(z_end, z0 * std::exp(0.5 * modes.max_real * horizon)) << what;
    } else {
      ++left;
      // Upright running is left: the unstable modes grow at least e-fold, or the run falls
      // or lifts a wheel first.
      EXPECT_TRUE(fell(future) || u_max >= std::exp(1.0) * u0) << what << ": |z_u| " << u0 << " -> at most " << u_max;
    }
  }
  EXPECT_EQ(checked, 50);
  EXPECT_GE(recovered, 10);  // both verdicts are among them
  EXPECT_GE(left, 10);
}

TEST(StudyFate, FinalSpeedOfARecoveredRunIsTheEnergysUprightSpeed) {
  const InitialConditions start{.phi_dot = 0.5, .v = 5.0};
  const Decided d = decide(start);
  ASSERT_EQ(d.fate, Fate::recovered);
  // 60 s on, the weave (Re lambda = -0.775 1/s at 5 m/s) has died out to e^-46: the speed is
  // the upright one. 1e-6 m/s: the tolerances (rtol 1e-8) keep the energy to about 1e-9.
  const SimulationResult future = continued(start, d.decided_at + 60.0);
  ASSERT_EQ(future.summary.status, SimulationStatus::completed) << future.summary.message;
  EXPECT_NEAR(future.summary.final.v, d.final_speed, 1e-6);
  EXPECT_GT(d.final_speed - start.v, 0.01);  // the push's energy is in the speed (0.0207 m/s)
}

/// The half amplitude of phi over the samples in [from, to]: half of max - min.
double half_amplitude(const Trajectory& samples, double from, double to) {
  double low = INFINITY, high = -INFINITY;
  for (const TrajectorySample& s : samples) {
    if (s.t < from || s.t > to) continue;
    low = std::min(low, s.q[kPhi]);
    high = std::max(high, s.q[kPhi]);
  }
  return 0.5 * (high - low);
}

TEST(StudyFate, BoundedWeaveIsToldFromADecayingAndAGrowingOne) {
  // Below v_w at 4 m/s a push of 1.5 rad/s settles on a periodic weave.
  const InitialConditions bounded{.phi_dot = 1.5, .v = 4.0};
  const Decided b = decide(bounded);
  ASSERT_EQ(b.fate, Fate::bounded_weave) << b.result.summary.message;
  const SimulationResult b_future = continued(bounded, b.decided_at + 60.0);
  ASSERT_FALSE(fell(b_future)) << b_future.summary.message;
  const double h1 = half_amplitude(b_future.trajectory, b.decided_at + 56.0, b.decided_at + 60.0);
  // A minute later the weave the rule extrapolated, to its tolerance of 1e-2.
  EXPECT_NEAR(h1, b.weave_half_amplitude, 1e-2 * b.weave_half_amplitude);
  EXPECT_GT(h1, 0.05);  // a weave, not a wobble

  // Inside (v_w, v_c) at 5 m/s the same push dies out.
  const InitialConditions decaying{.phi_dot = 1.5, .v = 5.0};
  const Decided d = decide(decaying);
  ASSERT_EQ(d.fate, Fate::recovered) << d.result.summary.message;
  const SimulationResult d_future = continued(decaying, d.decided_at + 20.0);
  EXPECT_LT(half_amplitude(d_future.trajectory, d.decided_at + 16.0, d.decided_at + 20.0),
            1e-3 * half_amplitude(d_future.trajectory, 0.0, d.decided_at));

  // At 3.5 m/s a small push grows (to a bounded weave of 0.3 rad).
  const InitialConditions growing{.phi_dot = 0.001, .v = 3.5};
  const Decided g = decide(growing);
  ASSERT_EQ(g.fate, Fate::weave_grows) << g.result.summary.message;
  const SimulationResult g_future = continued(growing, 30.0);
  EXPECT_TRUE(fell(g_future) || half_amplitude(g_future.trajectory, 25.0, 30.0) >
                                    10.0 * half_amplitude(g_future.trajectory, 0.0, std::max(g.decided_at, 2.0)));
}

TEST(StudyFate, SmallPushAboveTheCapsizeSpeedCapsizesAndFalls) {
  const InitialConditions start{.phi_dot = 0.1, .v = 7.0};
  const Decided d = decide(start);
  ASSERT_EQ(d.fate, Fate::capsizes) << d.result.summary.message;
  EXPECT_LT(d.decided_at, 5.0);  // decided long before the fall
  const SimulationResult future = continued(start, 200.0);
  EXPECT_TRUE(fell(future)) << future.summary.message;
}

}  // namespace
}  // namespace whipple::study
