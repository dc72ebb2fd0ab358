// The equations of motion at one state (whipple/nonlinear/eom.hpp) away from the linear model's
// reach: the static normal forces of Appendix A, the constraints at the returned state, the
// balance of energy and of the whole bicycle's momentum, Jet derivatives at a general state,
// and the bicycles the model refuses.
#include <gtest/gtest.h>

#include <ceres/jet.h>
#include <Eigen/Geometry>  // cross products

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "nonlinear_bicycles.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/linear/appendix_a.hpp"
#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/eom.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {
namespace {

/// A general state: leaned, steered, turning, with all three inputs applied.
struct GeneralState {
  double phi, delta, phi_dot, delta_dot, v, psi;
};

const std::vector<GeneralState> kStates = {
    {0.3, -0.4, 0.5, -1.2, 4.6, 0.7},
    {-0.8, 1.1, -0.3, 2.0, 2.0, -2.0},
    {0.05, 0.02, 0.0, 0.0, 10.0, 0.0},
    {1.0, 2.5, 1.0, -0.5, 1.0, 3.0},
};

GeneralizedInputs<double> inputs() {
  GeneralizedInputs<double> tau;
  tau.T_phi = 3.0;     // [N m]
  tau.T_delta = -2.0;  // [N m]
  tau.T_thetaR = 5.0;  // [N m]
  return tau;
}

EomCoordinates<double> coordinates_of(const GeneralState& s) {
  EomCoordinates<double> coordinates = test::lean_steer(s.phi, s.delta);
  coordinates[kEomXP] = 1.5;
  coordinates[kEomYP] = -0.5;
  coordinates[kEomPsi] = s.psi;
  coordinates[kEomThetaR] = 2.0;
  coordinates[kEomThetaF] = -1.0;
  return coordinates;
}

EquationsOfMotion<double> eom_at(const WhippleModel& model, const GeneralState& s) {
  return equations_of_motion(model, coordinates_of(s), test::speeds(model.parameters(), s.phi_dot, s.delta_dot, s.v),
                             inputs());
}

/// (q, u) advanced along (u, u') by a Jet: f(q, u) evaluated on them carries df/dt in its first
/// derivative. The smallest Jet the library compiles the model for (scalar.hpp); the other
/// five derivatives stay zero.
struct StateJets {
  using Jet = ceres::Jet<double, 6>;
  Vector8<Jet> q, u;
};

StateJets along_the_motion(const EquationsOfMotion<double>& eom) {
  StateJets s;
  for (int i = 0; i < kCoordinateCount; ++i) {
    s.q[i] = StateJets::Jet(eom.q[i], 0);
    s.q[i].v[0] = eom.u[i];
    s.u[i] = StateJets::Jet(eom.u[i], 0);
    s.u[i].v[0] = eom.u_dot[i];
  }
  return s;
}

TEST(NonlinearEom, UprightStaticNormalForcesAreThoseOfAppendixAAtAnySpeed) {
  // The forces solve a 13 x 13 system whose entries are of size m_T g and m_T: round-off
  // ~1e-16 of m_T g, times the system's condition (~100); 1e-14 bounds that (measured: at
  // most 1.5e-16 of m_T g, 15.8 digits).
  constexpr double kRelative = 1e-14;
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const BicycleParameters& p = bicycle.values;
    const WhippleModel model(p);
    const AppendixA a = appendix_a(p);
    const double weight = a.mT * p.g;              // (A 1)
    const double front = a.mT * p.g * a.xT / p.w;  // moments about P, (A 2)
    for (const double v : {0.0, 1.0, 4.6, 10.0}) {
      for (const double psi : {0.0, 0.7}) {
        EomCoordinates<double> coordinates = test::lean_steer(0.0, 0.0);
        coordinates[kEomPsi] = psi;
        const EquationsOfMotion<double> eom = equations_of_motion(model, coordinates, test::speeds(p, 0.0, 0.0, v));
        const ContactForces<double>& F = eom.contact_forces;
        const std::string where = bicycle.name + " at v = " + std::to_string(v);
        EXPECT_NEAR(F.front.normal, front, kRelative * weight) << where;
        EXPECT_NEAR(F.rear.normal, weight - front, kRelative * weight) << where;
        for (const double tangential : {F.front.longitudinal, F.front.lateral, F.rear.longitudinal, F.rear.lateral}) {
          EXPECT_NEAR(tangential, 0.0, kRelative * weight) << where;
        }
        // Straight running is an equilibrium: no acceleration (scale g / rR [1/s^2]).
        EXPECT_LT(eom.u_dot.cwiseAbs().maxCoeff(), kRelative * p.g / p.rR) << where;
      }
    }
  }
}

TEST(NonlinearEom, ConstraintsHoldAtTheReturnedState) {
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (const GeneralState& state : kStates) {
      const EquationsOfMotion<double> eom = eom_at(model, state);
      const DynamicsTerms<double> terms = dynamics_terms(model, eom.q, eom.u, inputs());
      const std::string where =
          bicycle.name + " at phi = " + std::to_string(state.phi) + ", delta = " + std::to_string(state.delta);
      // Phi is a sum of lengths of ~1 m: round-off 1e-16 m each.
      EXPECT_LT(std::abs(terms.Phi), 1e-15) << where;
      // G u: sums of 8 products of size |G| |u| computed to round-off.
      const double velocity_scale = terms.G.cwiseAbs().maxCoeff() * eom.u.cwiseAbs().maxCoeff();
      EXPECT_LT((terms.G * eom.u).cwiseAbs().maxCoeff(), 1e-14 * velocity_scale) << where;
      // d/dt (G u) = 0 along the returned motion, differentiating G(q) u with a Jet rather
      // than trusting the hand-written bias G_dot u of contact.hpp; and d/dt Phi = G_0 u = 0.
      const StateJets jets = along_the_motion(eom);
      const DynamicsTerms<StateJets::Jet> moving = dynamics_terms(model, jets.q, jets.u, {});
      const double acceleration_scale = terms.G.cwiseAbs().maxCoeff() * eom.u_dot.cwiseAbs().maxCoeff() +
                                        velocity_scale * eom.u.cwiseAbs().maxCoeff();
      for (int row = 0; row < kConstraintCount; ++row) {
        EXPECT_LT(std::abs((moving.G.row(row) * jets.u)(0).v[0]), 1e-13 * acceleration_scale)
            << where << " row " << row;
      }
      EXPECT_LT(std::abs(moving.Phi.v[0]), 1e-14 * velocity_scale) << where;
    }
  }
}

TEST(NonlinearEom, KanesEquationsForAnyRateSplitAgreeWithTheFullSolve) {
  // Two algorithms for the same accelerations and contact forces: the 13 x 13 index-1 solve
  // and Kane's equations, summed body by body (kane_terms), for the best split (what the
  // simulation's events use), the best with theta_B dependent (the explicit integrator's), the
  // fixed split (phi, delta, theta_R) of the equations of motion, and one with x_P' independent,
  // whose G_D takes the pivoted elimination throughout (AllowedMotions::factor: the others
  // eliminate the rear contact's rows in closed form).
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (const GeneralState& state : kStates) {
      const EquationsOfMotion<double> eom = eom_at(model, state);
      const TreeState<double> tree = tree_state(model, eom.q, eom.u);
      const DynamicsTerms<double> terms = dynamics_terms(model, tree, inputs());
      const SpeedPartition fixed{{kPhi, kDelta, kThetaR}, {kXP, kYP, kPsi, kThetaB, kThetaF}};
      const SpeedPartition x_P_independent{{kXP, kPhi, kDelta}, {kYP, kPsi, kThetaB, kThetaR, kThetaF}};
      // M u' - f by the tree's backward recursion, as the multipliers use it, against the
      // product with the assembled M and f: rounding of terms of the size of f.
      const Vector8<double> residual = generalized_residual(model, tree, tree_loads(model, tree), eom.u_dot, inputs());
      EXPECT_LT((residual - (terms.M * eom.u_dot - terms.f)).cwiseAbs().maxCoeff(),
                1e-12 * terms.f.cwiseAbs().maxCoeff())
          << bicycle.name;
      for (const SpeedPartition& split :
           {best_partition(terms.G), best_partition(terms.G, PitchRate::dependent), fixed, x_P_independent}) {
        const auto kane = constrained_accelerations(
            model, StateOnConstraints{eom.q, eom.u, tree, terms.G, AllowedMotions(terms.G, split)}, inputs());
        ASSERT_TRUE(kane.has_value()) << bicycle.name;
        const std::string where =
            bicycle.name + " at phi = " + std::to_string(state.phi) + ", delta = " + std::to_string(state.delta);
        // Both are backward stable solves of systems with condition numbers up to about
        // 1e4 here: rounding of 1e-16 amplified, 1e-11 of the largest entry (measured
        // 1.4e-14 for u' and 8.9e-15 for lambda at worst).
        EXPECT_LT((kane->u_dot - eom.u_dot).cwiseAbs().maxCoeff(), 1e-11 * eom.u_dot.cwiseAbs().maxCoeff()) << where;
        EXPECT_LT((kane->lambda - eom.lambda).cwiseAbs().maxCoeff(), 1e-11 * eom.lambda.cwiseAbs().maxCoeff()) << where;
      }
    }
  }
}

TEST(NonlinearEom, EnergyRateEqualsTheInputPower) {
  // d/dt (T + V) along the returned (u, u'), by a Jet through energy(): the contact and hinge
  // forces do no work, so it is T_phi phi' + T_delta delta' + T_thetaR theta_R' alone. The
  // terms of dE/dt are gravity's and the inertial powers, each up to m_T g |u| (with |u| the
  // largest rate times 1 m); round-off 1e-16 of each, summed over ~100 terms.
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    const double mTg = model.geometry().mT * model.geometry().g;
    for (const GeneralState& state : kStates) {
      const EquationsOfMotion<double> eom = eom_at(model, state);
      const StateJets jets = along_the_motion(eom);
      const double rate = energy(model, jets.q, jets.u).total().v[0];
      const GeneralizedInputs<double> tau = inputs();
      const double power = tau.T_phi * eom.u[kPhi] + tau.T_delta * eom.u[kDelta] + tau.T_thetaR * eom.u[kThetaR];
      const double scale = mTg * std::max(1.0, eom.u.cwiseAbs().maxCoeff());
      EXPECT_NEAR(rate, power, 1e-13 * scale)
          << bicycle.name << " at phi = " << state.phi << ", delta = " << state.delta;
    }
  }
}

TEST(NonlinearEom, ContactForcesBalanceTheWholeBicyclesMomentum) {
  // Newton-Euler for the four bodies together, unprojected: the rate of linear momentum is
  // gravity plus both contact forces, and the rate of angular momentum about the ground
  // origin is their moments plus the lean torque (the steer and drive torques are internal
  // pairs). This checks the multipliers and the rear normal force that the projected
  // equations leave implicit. Scale m_T g times 1 m; round-off of ~100 terms.
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    const ModelGeometry& g = model.geometry();
    for (const GeneralState& state : kStates) {
      const EquationsOfMotion<double> eom = eom_at(model, state);
      const TreeState<double> s = tree_state(model, eom.q, eom.u);
      const Vector3<double> z(0.0, 0.0, 1.0);
      const Vector3<double> F_front(eom.lambda[3], eom.lambda[4], eom.lambda[0]);
      const Vector3<double> F_rear(eom.lambda[1], eom.lambda[2], -eom.contact_forces.rear.normal);
      Vector3<double> momentum_rate = Vector3<double>::Zero(), angular_momentum_rate = momentum_rate;
      Vector3<double> moment = s.pose.p_P.cross(F_rear) + s.p_CF.cross(F_front) + inputs().T_phi * s.pose.x_Y;
      const Vector3<double> mass_centres[4] = {s.pose.p_Ro, s.pose.p_Bo, s.pose.p_Ho, s.pose.p_Fo};
      const std::array<Jacobian3x8<double>, 4> Jv = mass_centre_jacobians(s);
      int i = 0;
      for (const detail::BodyView<double>& b : detail::body_views(model, s)) {
        const Vector3<double> a = Jv[i] * eom.u_dot + b.a_bias;
        const Vector3<double> alpha = b.Jw * eom.u_dot + b.alpha_bias;
        const Eigen::Matrix3d I = detail::inertia_in_N(b);
        momentum_rate += b.inertia.m * a;
        angular_momentum_rate += mass_centres[i].cross(b.inertia.m * a) + I * alpha + b.omega.cross(I * b.omega);
        moment += mass_centres[i].cross(b.inertia.m * g.g * z);
        ++i;
      }
      const Vector3<double> force = g.mT * g.g * z + F_rear + F_front;
      const double scale = g.mT * g.g * std::max(1.0, s.pose.p_P.norm());
      const std::string where = bicycle.name + " at phi = " + std::to_string(state.phi);
      EXPECT_LT((momentum_rate - force).cwiseAbs().maxCoeff(), 1e-12 * scale) << where;
      EXPECT_LT((angular_momentum_rate - moment).cwiseAbs().maxCoeff(), 1e-12 * scale) << where;

      // The heading-frame components: the rear wheel heads along the yaw direction, the
      // front along its axle crossed with the ground normal.
      const Vector3<double> rear_heading(std::cos(state.psi), std::sin(state.psi), 0.0);
      const Vector3<double> front_heading = s.pose.n_F.cross(z).normalized();
      const ContactForces<double>& F = eom.contact_forces;
      EXPECT_NEAR(F.rear.longitudinal, F_rear.dot(rear_heading), 1e-12 * scale) << where;
      EXPECT_NEAR(F.rear.lateral, F_rear.dot(z.cross(rear_heading)), 1e-12 * scale) << where;
      EXPECT_NEAR(F.front.longitudinal, F_front.dot(front_heading), 1e-12 * scale) << where;
      EXPECT_NEAR(F.front.lateral, F_front.dot(z.cross(front_heading)), 1e-12 * scale) << where;
      EXPECT_EQ(F.front.normal, -F_front.z()) << where;
    }
  }
}

TEST(NonlinearEom, JetDerivativesAtAGeneralStateMatchCentralDifferences) {
  // The linearization differentiates the same code with Jets at states away from upright.
  // Central differences at h = eps^(1/3) are good to ~eps^(2/3) = 4e-11 relative to each
  // output's scale (its value for the round-off, its derivatives for the truncation);
  // third derivatives at these leaned, steered states are up to ~100 times the first,
  // hence 1e-8 of that scale.
  // The full linearization's Jet (scalar.hpp), seeded in the 10 coordinates and speeds; its
  // last two derivatives (the torques there) stay zero.
  using Jet = ceres::Jet<double, 12>;
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());
  const ParameterSet bicycle = benchmark_bicycle();
  const WhippleModel model(bicycle.values);
  for (const GeneralState& state : kStates) {
    Eigen::Matrix<double, 10, 1> x;
    x << coordinates_of(state), test::speeds(bicycle.values, state.phi_dot, state.delta_dot, state.v);
    const auto outputs = [&](const auto& y) {
      using T = typename std::decay_t<decltype(y)>::Scalar;
      GeneralizedInputs<T> tau;
      tau.T_phi = T(inputs().T_phi);
      tau.T_delta = T(inputs().T_delta);
      tau.T_thetaR = T(inputs().T_thetaR);
      const EquationsOfMotion<T> eom =
          equations_of_motion(model, EomCoordinates<T>(y.template head<7>()), EomSpeeds<T>(y.template tail<3>()), tau);
      Eigen::Matrix<T, 22, 1> out;
      out << eom.u, eom.u_dot, eom.lambda, eom.theta_B;
      return out;
    };
    Eigen::Matrix<Jet, 10, 1> x_jet;
    for (int k = 0; k < 10; ++k) x_jet[k] = Jet(x[k], k);
    const Eigen::Matrix<Jet, 22, 1> y_jet = outputs(x_jet);
    const Eigen::Matrix<double, 22, 1> y = outputs(x);
    Eigen::Matrix<double, 22, 10> difference;
    for (int k = 0; k < 10; ++k) {
      Eigen::Matrix<double, 10, 1> plus = x, minus = x;
      plus[k] += h;
      minus[k] -= h;
      difference.col(k) = (outputs(plus) - outputs(minus)) / (2.0 * h);
    }
    for (int i = 0; i < 22; ++i) {
      const double scale = std::max({1.0, std::abs(y[i]), difference.row(i).cwiseAbs().maxCoeff()});
      // Values: the same operations as in double, but Eigen vectorizes double products
      // (another summation order), and the solves amplify that round-off by their
      // condition (up to ~1e3 with the front wheel turned back at delta = 2.5).
      EXPECT_NEAR(y_jet[i].a, y[i], 1e-12 * scale) << "output " << i << " at phi = " << state.phi;
      for (int k = 0; k < 10; ++k) {
        EXPECT_NEAR(y_jet[i].v[k], difference(i, k), 1e-8 * scale)
            << "output " << i << " by input " << k << " at phi = " << state.phi;
      }
    }
  }
}

TEST(NonlinearEom, BicyclesWithoutWheelsAreRefused) {
  // The two-mass skate has rR = rF = 0: a legal linear model, no rolling contact point.
  const ParameterSet skate = load_bicycle(whipple::data_directory().string() + "/bicycles/TmsBenchmark.txt");
  try {
    const WhippleModel model(skate.values);
    ADD_FAILURE() << "the two-mass skate was accepted";
  } catch (const NonlinearModelError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("positive radius"), std::string::npos) << message;
    EXPECT_NE(message.find("rR = 0"), std::string::npos) << message;
  }
  BicycleParameters p = benchmark_bicycle().values;
  p.rF = 0.0;
  EXPECT_THROW(WhippleModel{p}, NonlinearModelError);
}

}  // namespace
}  // namespace whipple
