// The linearization about a steady turn with the speed held (speed_held_stability.hpp)
// against central differences of the equations of motion with theta_R'' = 0 imposed, and
// against the torque-held one at upright, where the rear-wheel rate decouples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "nonlinear_bicycles.hpp"
#include "whipple/nonlinear/eom.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

/// The turn near upright at lean phi and speed v: the one of smallest |steer|.
SteadyTurn near_upright(double phi, double v) {
  const TurnSearch found = find_turns(test::benchmark_model(), TurnRequest{phi, std::nullopt, v, std::nullopt});
  EXPECT_FALSE(found.turns.empty()) << "phi " << phi << " v " << v;
  return *std::min_element(found.turns.begin(), found.turns.end(),
                           [](auto& a, auto& b) { return std::abs(a.delta) < std::abs(b.delta); });
}

/// (phi'', delta'') at state x = (phi, delta, phi_dot, delta_dot) with the turn's rear rate
/// and steer torque, the drive torque chosen so that theta_R'' = 0: the accelerations are
/// affine in it, so it follows from the equations of motion at torques 0 and 1.
Eigen::Vector2d held_accelerations(const SteadyTurn& turn, const Eigen::Vector4d& x) {
  const auto eom = [&](double T_thetaR) {
    return equations_of_motion(test::benchmark_model(), test::lean_steer(x[0], x[1]),
                               EomSpeeds<double>(x[2], x[3], turn.theta_R_dot),
                               GeneralizedInputs<double>{0.0, turn.T_delta, T_thetaR})
        .u_dot;
  };
  const Vector8<double> u0 = eom(0.0), u1 = eom(1.0);
  const double T = -u0[kThetaR] / (u1[kThetaR] - u0[kThetaR]);
  return {u0[kPhi] + (u1[kPhi] - u0[kPhi]) * T, u0[kDelta] + (u1[kDelta] - u0[kDelta]) * T};
}

TEST(SpeedHeldTurns, LinearizationEqualsFiniteDifferencesWithTheRearRateHeld) {
  int turns = 0;
  for (const double v : {3.0, 6.0}) {
    for (const double phi : {0.05, 0.1, 0.2, 0.3, 0.5}) {
      const SteadyTurn turn = near_upright(phi, v);
      const SpeedHeldStability held =
          speed_held_stability(test::benchmark_model(), turn, DifferentiationMethod::automatic);
      const Eigen::Vector4d x0(turn.phi, turn.delta, 0.0, 0.0);
      Eigen::Matrix<double, 2, 4> fd;
      // Central differences with one Richardson extrapolation: error h^4 times the fifth
      // derivatives (1e-15 here) plus rounding 1e-16 of the terms of up to 100 1/s^2 over h.
      constexpr double h = 1e-3;
      for (int k = 0; k < 4; ++k) {
        const auto d = [&](double step) {
          Eigen::Vector4d xp = x0, xm = x0;
          xp[k] += step, xm[k] -= step;
          return Eigen::Vector2d((held_accelerations(turn, xp) - held_accelerations(turn, xm)) / (2.0 * step));
        };
        fd.col(k) = (4.0 * d(h / 2.0) - d(h)) / 3.0;
      }
      const double scale = held.A.bottomRows<2>().cwiseAbs().maxCoeff();
      // 1e-9 of the largest entry: the extrapolated differences' error, estimated above.
      EXPECT_LT((fd - held.A.bottomRows<2>()).cwiseAbs().maxCoeff(), 1e-9 * scale) << "phi " << phi << " v " << v;
      Eigen::Matrix4d A_fd = held.A;
      A_fd.bottomRows<2>() = fd;
      const Eigen::EigenSolver<Eigen::Matrix4d> eigen(A_fd, false);
      for (const std::complex<double>& lambda : held.eigenvalues) {
        double nearest = INFINITY;
        for (int i = 0; i < 4; ++i) nearest = std::min(nearest, std::abs(eigen.eigenvalues()[i] - lambda));
        // the matrices' difference above, times the eigenvalues' condition (below 100 here)
        EXPECT_LT(nearest, 1e-7 * scale) << "phi " << phi << " v " << v;
      }
      // A steady turn conserves the energy (turn_equations.hpp): no drive torque, to the
      // rounding of theta_R'' (1e-13 rad/s^2) over the response to 1 N m (0.1 1/(kg m^2)).
      EXPECT_LT(std::abs(held.T_thetaR), 1e-11);
      ++turns;
    }
  }
  EXPECT_EQ(turns, 10);
}

// At upright the rear-wheel rate decouples from the lateral motion (section 4(c)), so both
// held quantities give the lateral eigenvalues; near it they differ by the square of the lean
// (the coupling and the drive torque's lateral response are both odd in the lean).
TEST(SpeedHeldTurns, BothHeldQuantitiesGiveTheSameEigenvaluesAtUpright) {
  for (const double v : {2.0, 4.0, 6.0, 8.0}) {
    double previous = 0.0;
    for (const double phi : {1e-2, 1e-3, 1e-4}) {
      const SteadyTurn turn = near_upright(phi, v);
      const SpeedHeldStability held =
          speed_held_stability(test::benchmark_model(), turn, DifferentiationMethod::automatic);
      double worst = 0.0;
      for (int i = 0; i < 4; ++i)
        worst = std::max(worst, std::abs(held.eigenvalues[i] - turn.stability.eigenvalues[i]));
      // 1/s: quadratic in the lean, below 60 phi^2 (measured: 41.6 phi^2 at 2 m/s, 17.6 at
      // 4, 12.4 at 6), plus rounding 1e-13 of eigenvalues of up to 15 1/s
      EXPECT_LT(worst, 60.0 * phi * phi + 1e-12) << "v " << v << " phi " << phi;
      if (phi < 1e-2 && previous > 1e-9) {
        EXPECT_NEAR(previous / worst, 100.0, 5.0) << "not quadratic at v " << v;
      }
      previous = worst;
    }
  }
}

}  // namespace
}  // namespace whipple
