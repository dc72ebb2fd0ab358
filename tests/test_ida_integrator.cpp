// The IDA wrapper (whipple/integrators/ida_integrator.hpp) on a DAE with a known solution: one step at
// a time, the interpolant between steps, a start afresh in the middle, the step count across
// it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "whipple/integrators/ida_integrator.hpp"

namespace whipple {
namespace {

// y0' = -y0 and 0 = y1 - y0^2: y0 = exp(-t), y1 = exp(-2 t) from y = (1, 1), y' = (-1, -2).
void decay_residual(double, const double* y, const double* yp, double* r) {
  r[0] = yp[0] + y[0];
  r[1] = y[1] - y[0] * y[0];
}

IdaSettings decay_settings() {
  IdaSettings settings;
  settings.rtol = 1e-10;
  settings.atol = {1e-12, 1e-12};
  return settings;
}

// 1e-8: 100 rtol, room for the global error that local errors of rtol add up to over the
// steps of 2 s on a solution of order 1.
constexpr double kDecayError = 1e-8;

TEST(IdaIntegrator, StepsInterpolatesAndStartsAfreshOnTheSolution) {
  IdaIntegrator ida(decay_residual, 0.0, {1.0, 1.0}, {-1.0, -2.0}, decay_settings());
  ida.set_algebraic({false, true});
  ida.set_stop_time(2.0);
  std::vector<double> y(2);
  double t_last = 0.0;
  while (ida.t() < 1.0) {
    ASSERT_EQ(ida.step(1.0), AdvanceOutcome::reached) << ida.failure_message();
    EXPECT_GT(ida.t(), t_last);
    EXPECT_EQ(ida.step_time(), ida.t());
    // Midway in the step just taken, from its interpolating polynomial.
    const double t_mid = 0.5 * (t_last + ida.t());
    ida.interpolate(t_mid, y.data());
    EXPECT_NEAR(y[0], std::exp(-t_mid), kDecayError);
    t_last = ida.t();
  }
  EXPECT_NEAR(ida.y()[0], std::exp(-ida.t()), kDecayError);
  EXPECT_NEAR(ida.y()[1], std::exp(-2.0 * ida.t()), kDecayError);  // the algebraic unknown

  // Afresh at the exact solution: order one and a new first step, the count going on.
  const long steps = ida.steps();
  const double t = ida.t();
  const std::vector<double> y_exact = {std::exp(-t), std::exp(-2.0 * t)}, yp_exact = {-y_exact[0], -2.0 * y_exact[1]};
  ida.restart(t, y_exact.data(), yp_exact.data());
  EXPECT_EQ(ida.steps(), steps);
  AdvanceOutcome outcome = AdvanceOutcome::reached;
  while (outcome == AdvanceOutcome::reached && ida.t() < 2.0) outcome = ida.step(2.0);
  ASSERT_EQ(outcome, AdvanceOutcome::reached) << ida.failure_message();
  EXPECT_GT(ida.steps(), steps);
  EXPECT_EQ(ida.t(), 2.0);  // the stop time
  EXPECT_NEAR(ida.y()[0], std::exp(-2.0), kDecayError);
  EXPECT_NEAR(ida.y()[1], std::exp(-4.0), kDecayError);
}

}  // namespace
}  // namespace whipple
