// Steady turns against the model's own equations of motion, the upright linear model
// (Table 2), the mirror symmetry, and the linearization by finite differences.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "nonlinear_bicycles.hpp"
#include "reference_data.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/nonlinear/eom.hpp"
#include "whipple/turns/turn_equations.hpp"
#include "whipple/turns/turn_families.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

using ::testing::HasSubstr;

TurnSearch turns_for(std::optional<double> phi, std::optional<double> delta, std::optional<double> v,
                     std::optional<double> T_delta) {
  return find_turns(test::benchmark_model(), TurnRequest{phi, delta, v, T_delta});
}

/// The largest acceleration of the equations of motion at a turn, in lean, steer, pitch and
/// the wheel rates [rad/s^2].
double largest_acceleration(const SteadyTurn& turn) {
  EomCoordinates<double> coordinates = EomCoordinates<double>::Zero();
  coordinates[kEomPhi] = turn.phi;
  coordinates[kEomDelta] = turn.delta;
  const EquationsOfMotion<double> eom =
      equations_of_motion(test::benchmark_model(), coordinates, EomSpeeds<double>(0.0, 0.0, turn.theta_R_dot),
                          GeneralizedInputs<double>{0.0, turn.T_delta, 0.0});
  double largest = 0.0;
  for (const int i : {kPhi, kDelta, kThetaB, kThetaR, kThetaF}) largest = std::max(largest, std::abs(eom.u_dot[i]));
  return largest;
}

/// The size of the terms that cancel in a turn's accelerations, |b| + |a| s + |c T|
/// (turn_equations.hpp) [rad/s^2]: a zero is their rounding.
double term_size(const SteadyTurn& turn) {
  const TurnCoefficients c = TurnEquations(test::benchmark_model()).at(turn.phi, turn.delta);
  return c.gravity.norm() + c.velocity.norm() * turn.theta_R_dot * turn.theta_R_dot +
         c.torque.norm() * std::abs(turn.T_delta);
}

/// Whether the front wheel is within about 17 degrees of crosswise (|cos delta| < 0.3),
/// where the three speeds barely determine the others (G's block of the dependent rates is
/// nearly singular, nonlinear/eom.hpp) and every derivative is ill-conditioned.
bool nearly_crosswise(const SteadyTurn& turn) { return std::abs(std::cos(turn.delta)) < 0.3; }

// The turns near upright at speed v: their eigenvalues tend to the linear model's at v
// (section 5), which Table 2 prints, as the lean goes to 0; the difference is even in the
// lean (mirror symmetry), so it shrinks with its square.
TEST(SteadyTurns, EigenvaluesTendToTable2AsLeanAndSteerGoToZero) {
  const validation::PaperEigenvalueTable table =
      test::reference_eigenvalue_table("benchmark_table2b.json", "benchmark_table2c.json");
  for (const validation::PaperEigenvalueRow& row : table.rows) {
    if (!row.weave) continue;  // v = 0: no turn
    double previous = 0.0;
    for (const double phi : {1e-2, 1e-3, 1e-4}) {
      const TurnSearch found = turns_for(phi, std::nullopt, row.v, std::nullopt);
      // the turn that shrinks to upright: the one of smallest |steer|
      const auto near_upright = std::min_element(found.turns.begin(), found.turns.end(), [](auto& a, auto& b) {
        return std::abs(a.delta) < std::abs(b.delta);
      });
      ASSERT_NE(near_upright, found.turns.end()) << "v = " << row.v;
      const auto& lambda = near_upright->stability.eigenvalues;
      const std::vector<std::complex<double>> paper = {*row.weave, std::conj(*row.weave), row.capsize, row.castering};
      const double r2 = phi * phi + near_upright->delta * near_upright->delta;
      double worst = 0.0;
      for (const std::complex<double>& p : paper) {
        double nearest = INFINITY;
        for (const auto& l : lambda) nearest = std::min(nearest, std::abs(l - p));
        worst = std::max(worst, nearest);
      }
      // Quadratic in the distance from upright, r^2 = phi^2 + delta^2: at most 20 r^2 1/s
      // here (measured: 7.6 r^2 at 1 m/s, 16.6 r^2 at 3 m/s, 1.7 r^2 at 10 m/s); plus the
      // paper's printed rounding, 5e-15 of values of up to 15 1/s.
      EXPECT_LT(worst, 20.0 * r2 + 1e-13) << "v = " << row.v << ", phi = " << phi;
      if (phi < 1e-2 && previous > 1e-9) {
        // a lean 10 times smaller: 100 times closer (measured: 100.0 to 4 digits)
        EXPECT_NEAR(previous / worst, 100.0, 5.0) << "not quadratic at v = " << row.v;
      }
      previous = worst;
      // 1/s: the rounding of A's entries of up to 100 1/s^2 (measured: below 1e-15)
      EXPECT_LT(std::abs(near_upright->stability.family_eigenvalue), 1e-12);
    }
  }
}

// Hands-free turns near upright exist at the speed where the capsize root passes 0 (the
// static divergence of (5.3) at v_c: det(g K0 + v^2 K2) = 0).
TEST(SteadyTurns, HandsFreeTurnsNearUprightRunAtTheCapsizeSpeed) {
  const CriticalSpeeds speeds = critical_speeds(linear_model(benchmark_bicycle().values), benchmark_bicycle().values.g);
  ASSERT_TRUE(speeds.v_c);
  const TurnSearch found = turns_for(1e-4, std::nullopt, std::nullopt, 0.0);
  const auto near_upright = std::min_element(found.turns.begin(), found.turns.end(),
                                             [](auto& a, auto& b) { return std::abs(a.delta) < std::abs(b.delta); });
  ASSERT_NE(near_upright, found.turns.end());
  // v - v_c is quadratic in the lean (measured: -2.6e-8 m/s at 1e-4 rad).
  EXPECT_NEAR(near_upright->v, *speeds.v_c, 1e-7);
}

// Every turn of the searches and of the hands-free families is a zero of the equations of
// motion in all five accelerations that a steady motion keeps at zero.
TEST(SteadyTurns, EveryTurnSatisfiesTheEquationsOfMotion) {
  int turns = 0;
  for (const double phi : {0.05, 0.2, 0.6, -0.4}) {
    for (const TurnSearch& found :
         {turns_for(phi, std::nullopt, std::nullopt, 0.0), turns_for(phi, std::nullopt, 5.0, std::nullopt),
          turns_for(phi, std::nullopt, std::nullopt, 0.5)}) {
      for (const SteadyTurn& turn : found.turns) {
        ++turns;
        // Rounding of the terms that cancel: absolute 1e-12 rad/s^2 where they are below
        // 5 rad/s^2 (measured: 2e-14), as at most turns of moderate speed and torque; 2e-13
        // of them where larger (measured: 7e-15 of them here, 8e-14 on the families at leans
        // beyond 80 degrees and speeds near 20 m/s), and 1e-12 of them with the front wheel
        // nearly crosswise (measured: 3.4e-13).
        const double relative = nearly_crosswise(turn) ? 1e-12 : 2e-13;
        EXPECT_LT(largest_acceleration(turn), std::max(1e-12, relative * term_size(turn)))
            << "phi " << turn.phi << " delta " << turn.delta;
      }
    }
  }
  EXPECT_GT(turns, 20);
}

TEST(SteadyTurns, TheMirroredTurnHasTheSameSpeedAndEigenvalues) {
  const TurnSearch right = turns_for(0.3, std::nullopt, std::nullopt, 0.0),
                   left = turns_for(-0.3, std::nullopt, std::nullopt, 0.0);
  ASSERT_EQ(right.turns.size(), left.turns.size());
  ASSERT_GE(right.turns.size(), 3u);
  for (std::size_t k = 0; k < right.turns.size(); ++k) {
    const SteadyTurn& a = right.turns[k];
    const SteadyTurn& b = left.turns[right.turns.size() - 1 - k];  // steer ascending: mirrored order
    // The mirror image is exact in the model; the roots are each converged to adjacent
    // doubles by Brent's method, so they agree to a few units of rounding: 100 of them
    // (measured: steer 4e-16 rad, speed 2.5e-15 relative, radius and yaw rate likewise).
    EXPECT_NEAR(b.delta, -a.delta, 1e-14);
    EXPECT_NEAR(b.v, a.v, 1e-13 * a.v);
    EXPECT_NEAR(b.radius, a.radius, 1e-13 * a.radius);
    EXPECT_NEAR(b.psi_dot, -a.psi_dot, 1e-13 * std::abs(a.psi_dot));
    for (int i = 0; i < 4; ++i) {
      // 1/s: the eigenvalues of matrices that agree to rounding (measured: 2.6e-14 relative).
      EXPECT_NEAR(std::abs(b.stability.eigenvalues[i] - a.stability.eigenvalues[i]), 0.0,
                  1e-12 * std::abs(a.stability.eigenvalues[i]));
    }
    EXPECT_EQ(a.stability.stable, b.stability.stable);
  }
}

// The same linearization by automatic differentiation and by central differences with one
// Richardson step (nonlinear/linearization.hpp), about turns of every kind.
TEST(SteadyTurns, AutomaticAndFiniteDifferencesAgreeToEightDigits) {
  for (const TurnSearch& found :
       {turns_for(0.2, 0.05, std::nullopt, std::nullopt), turns_for(0.1, std::nullopt, std::nullopt, 0.0),
        turns_for(0.4, std::nullopt, 3.0, std::nullopt)}) {
    for (const SteadyTurn& turn : found.turns) {
      if (nearly_crosswise(turn)) continue;  // the differences' error grows there: 2.7e-8 measured
      const TurnStability ad = turn_stability(test::benchmark_model(), turn, DifferentiationMethod::automatic);
      const TurnStability fd = turn_stability(test::benchmark_model(), turn, DifferentiationMethod::finite_differences);
      for (int row = 2; row < 5; ++row) {
        // 8 digits relative to the row's largest entry (measured: 2.8e-10; the differences'
        // error is about eps^(4/5) of the scale on which the accelerations vary, which is
        // shorter than 1 rad at the turns of large steer).
        const double scale = ad.A.row(row).cwiseAbs().maxCoeff();
        EXPECT_LT((ad.A.row(row) - fd.A.row(row)).cwiseAbs().maxCoeff(), 1e-8 * scale)
            << "row " << row << " at phi " << turn.phi << " delta " << turn.delta;
      }
    }
  }
}

TEST(SteadyTurns, BothAnglesGiveTheSpeedAndTheTorqueOrTheReasonThereIsNone) {
  const TurnSearch found = turns_for(0.2, 0.05, std::nullopt, std::nullopt);
  ASSERT_EQ(found.turns.size(), 1u);
  EXPECT_LT(largest_acceleration(found.turns[0]), 1e-12);  // rad/s^2, as above
  const TurnSearch none = turns_for(0.2, -0.05, std::nullopt, std::nullopt);
  EXPECT_TRUE(none.turns.empty());
  EXPECT_THAT(none.no_turn_reason, HasSubstr("v^2 = -"));
  EXPECT_THAT(turns_for(0.2, 0.0, std::nullopt, std::nullopt).no_turn_reason, HasSubstr("straight running"));
}

std::string refusal(const TurnRequest& request) {
  try {
    request.validate();
  } catch (const TurnRequestError& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

TEST(SteadyTurns, ARequestThatBreaksARuleIsRefusedNamingIt) {
  EXPECT_THAT(refusal({0.1, std::nullopt, std::nullopt, std::nullopt}),
              HasSubstr("two of lean, steer, speed and steer torque: 1 given"));
  EXPECT_THAT(refusal({0.1, 0.1, 5.0, std::nullopt}), HasSubstr("3 given"));
  EXPECT_THAT(refusal({std::nullopt, std::nullopt, 5.0, 0.0}), HasSubstr("its lean or its steer"));
  EXPECT_THAT(refusal({NAN, std::nullopt, 5.0, std::nullopt}), HasSubstr("lean phi is not finite"));
  EXPECT_THAT(refusal({0.1, std::nullopt, INFINITY, std::nullopt}), HasSubstr("speed v is not finite"));
  EXPECT_THAT(refusal({1.6, std::nullopt, 5.0, std::nullopt}),
              HasSubstr("lean phi = 1.6000000000000001 rad: a turn's lean is below pi/2"));
  EXPECT_THAT(refusal({std::nullopt, 4.0, 5.0, std::nullopt}), HasSubstr("steer delta = 4 rad"));
}

// The hands-free families of the benchmark bicycle: every point a turn, and one family
// through upright at v_c.
TEST(SteadyTurns, HandsFreeFamiliesAreTurnsAndOneLeavesUprightAtTheCapsizeSpeed) {
  const std::vector<TurnFamily> families = trace_turn_families(test::benchmark_model(), FamilyOptions{});
  ASSERT_GE(families.size(), 3u);
  double closest_to_upright = INFINITY, its_speed = 0.0;
  for (const TurnFamily& family : families) {
    for (const SteadyTurn& turn : family.turns) {
      EXPECT_EQ(turn.T_delta, 0.0);
      const double relative = nearly_crosswise(turn) ? 1e-12 : 2e-13;  // as above
      EXPECT_LT(largest_acceleration(turn), std::max(1e-12, relative * term_size(turn)))
          << "phi " << turn.phi << " delta " << turn.delta << " v " << turn.v;
      const double r = std::hypot(turn.phi, turn.delta);
      if (r < closest_to_upright) closest_to_upright = r, its_speed = turn.v;
    }
  }
  const CriticalSpeeds speeds = critical_speeds(linear_model(benchmark_bicycle().values), benchmark_bicycle().values.g);
  ASSERT_LT(closest_to_upright, 0.02);  // rad: within two steps of the curve
  // m/s: v - v_c is quadratic in r (measured: -2.4 (m/s)/rad^2, -5e-5 m/s at the closest
  // point, r = 0.0044 rad); 1e-2 holds for any r within the bound above at 25 (m/s)/rad^2.
  EXPECT_NEAR(its_speed, *speeds.v_c, 1e-2);
}

/// The distance from (phi, delta) to the polyline of a family in the lean-steer plane, the
/// steer taken modulo 2 pi [rad].
double distance_to(const TurnFamily& family, double phi, double delta) {
  double nearest = INFINITY;
  for (std::size_t k = 0; k + 1 < family.turns.size(); ++k) {
    const SteadyTurn &a = family.turns[k], &b = family.turns[k + 1];
    const double ex = b.phi - a.phi, ey = std::remainder(b.delta - a.delta, 2.0 * M_PI);
    const double dx = phi - a.phi, dy = std::remainder(delta - a.delta, 2.0 * M_PI);
    const double along = std::clamp((dx * ex + dy * ey) / (ex * ex + ey * ey), 0.0, 1.0);
    nearest = std::min(nearest, std::hypot(dx - along * ex, dy - along * ey));
  }
  return nearest;
}

// The model is mirror-symmetric (lean and steer negated), so the families are: every point's
// mirror image lies on a traced family, and has the same speed and stability there.
TEST(SteadyTurns, HandsFreeFamiliesAreMirrorSymmetric) {
  const FamilyOptions options;
  const std::vector<TurnFamily> families = trace_turn_families(test::benchmark_model(), options);
  double worst_inside = 0.0, worst_end = 0.0;
  int points = 0;
  for (const TurnFamily& family : families) {
    for (std::size_t k = 0; k < family.turns.size(); ++k) {
      const SteadyTurn& turn = family.turns[k];
      double nearest = INFINITY;
      for (const TurnFamily& other : families) nearest = std::min(nearest, distance_to(other, -turn.phi, -turn.delta));
      const bool end = k == 0 || k + 1 == family.turns.size();
      (end ? worst_end : worst_inside) = std::max(end ? worst_end : worst_inside, nearest);
      ++points;
    }
  }
  EXPECT_GT(points, 1000);
  // rad: the mirror image is on the mirrored curve to rounding, and the chords between the
  // points stray from the curve by kappa h^2 / 8 (h = 0.01 rad; the curvature kappa reaches
  // about 40 1/rad at the bends near steer +-2.98 rad: 5e-4 rad; measured 6.3e-4).
  EXPECT_LT(worst_inside, 2e-3);
  // A family ends where its points stop being turns in range or the tracing meets a traced
  // curve; the two sides end at their own points, within a step of each other (measured
  // 2.6e-3 rad).
  EXPECT_LT(worst_end, options.step);
}

}  // namespace
}  // namespace whipple
