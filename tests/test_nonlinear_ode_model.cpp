// The explicit integrator's model (simulation/ode_model.hpp) and the tree recursion its
// right-hand side uses (body_velocities, generalized_forces, best_partition): each against
// what it replaces or claims.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/QR>

#include "nonlinear_bicycles.hpp"
#include "simulation/ode_model.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/kinematics.hpp"
#include "whipple/nonlinear/pitch.hpp"
#include "whipple/simulation/trajectory.hpp"

namespace whipple {
namespace {

/// A configuration on the ground with lean and steer drawn from +-0.6 rad, and rates.
struct DrawnState {
  Vector8<double> q;
  Vector8<double> r;
};

DrawnState draw(const WhippleModel& model, std::mt19937_64& generator) {
  std::uniform_real_distribution<double> angle(-0.6, 0.6), rate(-3.0, 3.0), position(-5.0, 5.0);
  DrawnState s;
  s.q << position(generator), position(generator), angle(generator), angle(generator), 0.0, angle(generator),
      10.0 * angle(generator), 10.0 * angle(generator);
  s.q[kThetaB] = solve_pitch(model, s.q[kPhi], s.q[kDelta]);
  for (int i = 0; i < kCoordinateCount; ++i) s.r[i] = rate(generator);
  return s;
}

TEST(BodyVelocities, AreTheJacobiansTimesTheRates) {
  // Two ways to the same sums of cross products of unit vectors and lever arms of about a
  // metre, with rates of a few rad/s: rounding of a few 1e-16 of terms of size 10, so 1e-14.
  std::mt19937_64 generator(20261217);
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (int k = 0; k < 20; ++k) {
      const DrawnState s = draw(model, generator);
      const TreeState<double> tree = tree_geometry(model, s.q);
      const BodyVelocities<double> b = body_velocities(tree.pose, s.r);
      const std::array<const Jacobian3x8<double>*, 4> Jw = {&tree.Jw.R, &tree.Jw.B, &tree.Jw.H, &tree.Jw.F};
      const std::array<Jacobian3x8<double>, 4> Jv = mass_centre_jacobians(tree);
      for (std::size_t body = 0; body < 4; ++body) {
        EXPECT_LT((b.omega[body] - *Jw[body] * s.r).cwiseAbs().maxCoeff(), 1e-14) << bicycle.name << " body " << body;
        EXPECT_LT((b.v[body] - Jv[body] * s.r).cwiseAbs().maxCoeff(), 1e-14) << bicycle.name << " body " << body;
      }
    }
  }
}

TEST(GeneralizedForces, AreTheTransposedJacobiansTimesTheWrenches) {
  // The backward recursion against sum_i Jv_i^T F_i + Jw_i^T T_i with random wrenches of
  // size 10 and lever arms of about a metre: rounding of a few 1e-16 of sums of some ten
  // terms of size 10, so 1e-13.
  std::mt19937_64 generator(20261218);
  std::uniform_real_distribution<double> load(-10.0, 10.0);
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (int k = 0; k < 20; ++k) {
      const DrawnState s = draw(model, generator);
      const TreeState<double> tree = tree_geometry(model, s.q);
      BodyWrenches<double> w;
      for (std::size_t body = 0; body < 4; ++body)
        for (int i = 0; i < 3; ++i) {
          w.force[body][i] = load(generator);
          w.torque[body][i] = load(generator);
        }
      const std::array<const Jacobian3x8<double>*, 4> Jw = {&tree.Jw.R, &tree.Jw.B, &tree.Jw.H, &tree.Jw.F};
      const std::array<Jacobian3x8<double>, 4> Jv = mass_centre_jacobians(tree);
      Vector8<double> Q = Vector8<double>::Zero();
      for (std::size_t body = 0; body < 4; ++body)
        Q += Jv[body].transpose() * w.force[body] + Jw[body]->transpose() * w.torque[body];
      EXPECT_LT((generalized_forces(tree.pose, w) - Q).cwiseAbs().maxCoeff(), 1e-13) << bicycle.name;
    }
  }
}

/// The dependent columns as Eigen's general column-pivoted Householder QR picks them, with
/// theta_B's first for PitchRate::dependent.
std::array<int, 5> eigen_pivoted_columns(const ConstraintJacobian<double>& G, PitchRate pitch_rate) {
  std::array<bool, kCoordinateCount> is_dependent{};
  ConstraintJacobian<double> A = G;
  if (pitch_rate == PitchRate::dependent) {
    const Eigen::Matrix<double, 5, 1> g = G.col(kThetaB);
    A -= g * (g.transpose() * G) / g.squaredNorm();
    A.col(kThetaB).setZero();
    is_dependent[kThetaB] = true;
  }
  const Eigen::ColPivHouseholderQR<ConstraintJacobian<double>> qr(A);
  for (int k = 0, picked = is_dependent[kThetaB] ? 1 : 0; picked < 5; ++k) {
    const int c = qr.colsPermutation().indices()[k];
    if (is_dependent[c]) continue;
    is_dependent[c] = true;
    ++picked;
  }
  std::array<int, 5> dependent{};
  for (int c = 0, d = 0; c < kCoordinateCount; ++c)
    if (is_dependent[c]) dependent[d++] = c;
  return dependent;
}

/// Whether best_partition picks Eigen's columns, or, where a tie of two columns' norms (the
/// simplified benchmark's identical wheels upright) is broken differently by rounding, a
/// block of the same condition to 1e-12.
::testing::AssertionResult picks_as_eigen(const ConstraintJacobian<double>& G, PitchRate pitch_rate) {
  const SpeedPartition picked = best_partition(G, pitch_rate);
  SpeedPartition eigen = picked;
  eigen.dependent = eigen_pivoted_columns(G, pitch_rate);
  if (picked.dependent == eigen.dependent) return ::testing::AssertionSuccess();
  const double condition = partition_condition(G, picked), eigen_condition = partition_condition(G, eigen);
  if (std::abs(condition - eigen_condition) <= 1e-12 * eigen_condition) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "condition " << condition << " where Eigen's columns have " << eigen_condition
                                       << "\n"
                                       << G;
}

TEST(BestPartition, PicksTheColumnsOfEigensColumnPivotedQr) {
  // The same greedy choice by another factorization: only a near tie between two columns'
  // norms could tell them apart. At the upright start x_P's and y_P's columns tie exactly,
  // and with identical wheels theta_R's and theta_F's.
  std::mt19937_64 generator(20261219);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    std::vector<Vector8<double>> configurations = {Vector8<double>::Zero()};
    configurations.front()[kThetaB] = solve_pitch(model, 0.0, 0.0);
    for (int k = 0; k < 50; ++k) configurations.push_back(draw(model, generator).q);
    for (const Vector8<double>& q : configurations) {
      const ConstraintJacobian<double> G = constraint_jacobian(tree_geometry(model, q));
      for (const PitchRate pitch_rate : {PitchRate::free, PitchRate::dependent})
        EXPECT_TRUE(picks_as_eigen(G, pitch_rate)) << bicycle.name << " at q = " << q.transpose();
    }
  }
  for (int k = 0; k < 1000; ++k) {
    ConstraintJacobian<double> G;
    for (int i = 0; i < G.size(); ++i) G.data()[i] = entry(generator);
    for (const PitchRate pitch_rate : {PitchRate::free, PitchRate::dependent})
      EXPECT_EQ(best_partition(G, pitch_rate).dependent, eigen_pivoted_columns(G, pitch_rate)) << "draw " << k;
  }
}

class OdeModelKept : public ::testing::Test {
 protected:
  OdeModelKept() : model_(test::nonlinear_bicycles().front().values) {
    q_ = Vector8<double>::Zero();
    q_[kPhi] = 0.1;
    q_[kDelta] = 0.2;
    q_[kThetaB] = solve_pitch(model_, q_[kPhi], q_[kDelta]);
    G_ = constraint_jacobian(tree_geometry(model_, q_));
    split_ = best_partition(G_, PitchRate::dependent);
  }

  /// x of the state with independent rates (0.5 + k, -0.3, -15) in the split's order.
  ode::Vector x(const ode::OdeModel& ode, int k) const {
    ode::Vector x = ode.pack(q_, Vector8<double>::Zero());
    x[ode::kSpeeds] = 0.5 + k;
    x[ode::kSpeeds + 1] = -0.3;
    x[ode::kSpeeds + 2] = -15.0;
    return x;
  }

  // The input T_delta = t, so that an evaluation kept at one time cannot serve another.
  static GeneralizedInputs<double> steer_torque_t(double t, const Vector8<double>&, const Vector8<double>&) {
    return {0.0, t, 0.0};
  }

  WhippleModel model_;
  Vector8<double> q_;
  ConstraintJacobian<double> G_;
  SpeedPartition split_;
};

TEST_F(OdeModelKept, AnEvaluationIsTheStatesOwn) {
  ode::OdeModel ode(model_, split_, q_[kThetaB], &steer_torque_t);
  const ode::Vector x0 = x(ode, 0);
  const ode::Evaluation& e = ode.evaluate(0.25, x0.data());
  // The state x stands for, and Kane's accelerations of it (state_forces, a separate solve of
  // the same equations): rounding of the pitch Newton's last step, far below 1e-12.
  const StateOnConstraints fresh = ode.unpack(x0.data());
  EXPECT_LT((e.state.q - fresh.q).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((e.state.u - fresh.u).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((e.state.G * e.state.u).cwiseAbs().maxCoeff(), 1e-13);  // G u = 0 by construction
  EXPECT_EQ(e.tau.T_delta, 0.25);
  const Vector8<double> u_dot = state_forces(model_, fresh, {0.0, 0.25, 0.0}).u_dot;
  EXPECT_LT((e.u_dot - u_dot).cwiseAbs().maxCoeff(), 1e-12 * u_dot.cwiseAbs().maxCoeff());
  // The derivative is (u of the free coordinates, u' of the independent rates).
  ode::Vector x_dot;
  ode.derivative(0.25, x0.data(), x_dot.data());
  for (int i = 0; i < ode::kSpeeds; ++i) EXPECT_EQ(x_dot[i], e.state.u[kFreeCoordinates[i]]);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(x_dot[ode::kSpeeds + j], e.u_dot[split_.independent[j]]);
}

TEST_F(OdeModelKept, AnEvaluationKeptForTheRightHandSideServesTheRootFunctions) {
  // evaluate() of a (t, x) the right-hand side has just evaluated is that evaluation, not a
  // new solve (the inputs, asked for once per solve, are not asked for again), and its
  // contact forces (the root functions') are those of a fresh state, to the rounding of the
  // pitch Newton's last step.
  int solves = 0;
  ode::OdeModel ode(model_, split_, q_[kThetaB],
                    [&solves](double t, const Vector8<double>& q, const Vector8<double>& u) {
                      ++solves;
                      return steer_torque_t(t, q, u);
                    });
  const ode::Vector x1 = x(ode, 1);
  ode::Vector x_dot;
  ode.derivative(0.5, x1.data(), x_dot.data());
  const ode::Evaluation& e = ode.evaluate(0.5, x1.data());
  EXPECT_EQ(solves, 1);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(e.u_dot[split_.independent[j]], x_dot[ode::kSpeeds + j]);
  const StateOnConstraints fresh = ode.unpack(x1.data());
  const ContactForces<double> kept = state_forces(model_, e.state, e.u_dot, e.tau).contact;
  const ContactForces<double> solved = state_forces(model_, fresh, {0.0, 0.5, 0.0}).contact;
  EXPECT_NEAR(kept.rear.normal, solved.rear.normal, 1e-11 * std::abs(solved.rear.normal));
  EXPECT_NEAR(kept.front.normal, solved.front.normal, 1e-11 * std::abs(solved.front.normal));
}

TEST_F(OdeModelKept, TheTwoUsedLastAreKeptAndTimeIsPartOfTheKey) {
  ode::OdeModel ode(model_, split_, q_[kThetaB], &steer_torque_t);
  const ode::Vector x1 = x(ode, 1), x2 = x(ode, 2), x3 = x(ode, 3);
  const ode::Evaluation* first = &ode.evaluate(0.0, x1.data());
  const double lean_rate = first->state.u[kPhi];
  EXPECT_EQ(&ode.evaluate(0.0, x1.data()), first);  // kept: the same evaluation
  ode.evaluate(0.0, x2.data());
  EXPECT_EQ(&ode.evaluate(0.0, x1.data()), first);  // used again: now the more recent one
  ode.evaluate(0.0, x3.data());                     // replaces x2's
  EXPECT_EQ(first->state.u[kPhi], lean_rate);       // x1's is still there
  EXPECT_EQ(&ode.evaluate(0.0, x1.data()), first);
  // Another time is another evaluation: the inputs may depend on it.
  EXPECT_EQ(ode.evaluate(1.0, x1.data()).tau.T_delta, 1.0);
  EXPECT_EQ(ode.evaluate(0.0, x3.data()).tau.T_delta, 0.0);
}

TEST_F(OdeModelKept, ANewSplitForgetsTheKeptEvaluations) {
  ode::OdeModel ode(model_, split_, q_[kThetaB], &steer_torque_t);
  const ode::Vector x1 = x(ode, 1);
  ode.evaluate(0.0, x1.data());
  // Another regular split with theta_B dependent: the same x now holds other rates.
  const SpeedPartition other{{kPhi, kDelta, kThetaF}, {kXP, kYP, kPsi, kThetaB, kThetaR}};
  ASSERT_NE(other.independent, split_.independent);
  ASSERT_TRUE(AllowedMotions(G_, other).regular());
  ode.set_partition(other);
  const ode::Evaluation& e = ode.evaluate(0.0, x1.data());
  for (int j = 0; j < 3; ++j) EXPECT_EQ(e.state.u[other.independent[j]], x1[ode::kSpeeds + j]);
}

}  // namespace
}  // namespace whipple
