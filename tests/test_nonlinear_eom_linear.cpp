// The key proof that the Newton-Euler model (whipple/nonlinear/eom.hpp) is the paper's bicycle: at
// upright straight running its lean and steer accelerations, differentiated with respect to
// (phi, delta, phi', delta') and (T_phi, T_delta), reproduce the state-space form of (5.3)
// built from Appendix A (whipple::linear, an independent derivation), for every bicycle and
// at several speeds. Differentiated twice: by central differences of the double code, and
// exactly by ceres::Jet through the same templated code.
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <cmath>
#include <limits>

#include "nonlinear_bicycles.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/nonlinear/eom.hpp"

namespace whipple {
namespace {

constexpr double kSpeeds[] = {0.0, 1.0, 2.0, 4.6, 5.5, 7.0, 10.0};  // [m/s]

/// The rows of x' = A x + B u that the eom gives: (phi'', delta'') as a function of
/// x = (phi, delta, phi', delta') and u = (T_phi, T_delta) at forward speed v.
template <class T>
Eigen::Matrix<T, 2, 1> lean_steer_accelerations(const WhippleModel& model, double v,
                                                const Eigen::Matrix<T, 6, 1>& x_u) {
  EomCoordinates<T> coordinates = EomCoordinates<T>::Zero();
  coordinates[kEomPhi] = x_u[0];
  coordinates[kEomDelta] = x_u[1];
  const EomSpeeds<T> speeds(x_u[2], x_u[3], T(-v / model.geometry().rR));
  GeneralizedInputs<T> tau;
  tau.T_phi = x_u[4];
  tau.T_delta = x_u[5];
  const EquationsOfMotion<T> eom = equations_of_motion(model, coordinates, speeds, tau);
  return {eom.u_dot[kPhi], eom.u_dot[kDelta]};
}

/// The last two rows of [A B] from (5.3): what the eom's Jacobian must equal.
Eigen::Matrix<double, 2, 6> linear_rows(const BicycleParameters& p, double v) {
  const LinearModel linear = linear_model(p);
  Eigen::Matrix<double, 2, 6> AB;
  AB << state_matrix(linear, v, p.g).bottomRows<2>(), input_matrix(linear).bottomRows<2>();
  return AB;
}

Eigen::Matrix<double, 2, 6> central_differences(const WhippleModel& model, double v, double h) {
  Eigen::Matrix<double, 2, 6> J;
  for (int k = 0; k < 6; ++k) {
    Eigen::Matrix<double, 6, 1> plus = Eigen::Matrix<double, 6, 1>::Zero(), minus = plus;
    plus[k] = h;
    minus[k] = -h;
    J.col(k) = (lean_steer_accelerations(model, v, plus) - lean_steer_accelerations(model, v, minus)) / (2.0 * h);
  }
  return J;
}

Eigen::Matrix<double, 2, 6> jet_jacobian(const WhippleModel& model, double v) {
  using Jet = ceres::Jet<double, 6>;
  Eigen::Matrix<Jet, 6, 1> x_u;
  for (int k = 0; k < 6; ++k) x_u[k] = Jet(0.0, k);
  const Eigen::Matrix<Jet, 2, 1> a = lean_steer_accelerations(model, v, x_u);
  Eigen::Matrix<double, 2, 6> J;
  J << a[0].v.transpose(), a[1].v.transpose();
  return J;
}

double relative_difference(const Eigen::Matrix<double, 2, 6>& J, const Eigen::Matrix<double, 2, 6>& AB) {
  return (J - AB).cwiseAbs().maxCoeff() / AB.cwiseAbs().maxCoeff();
}

TEST(NonlinearEomLinear, CentralDifferencesReproduceTheStateSpaceFormOfTheLinearModel) {
  // Step h = eps^(1/3): the central difference's truncation error h^2 |f'''| / 6 and its
  // round-off eps |f| / h are then both of order eps^(2/3) = 4e-11 relative to |A|
  // (measured: at most 1e-10, i.e. 10 digits). 1e-9 leaves a factor 10 for bicycles with
  // larger third derivatives.
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());
  constexpr double kTolerance = 1e-9;
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (const double v : kSpeeds) {
      const Eigen::Matrix<double, 2, 6> AB = linear_rows(bicycle.values, v);
      const Eigen::Matrix<double, 2, 6> J = central_differences(model, v, h);
      EXPECT_LT(relative_difference(J, AB), kTolerance) << bicycle.name << " at v = " << v << "\neom:\n"
                                                        << J << "\nlinear:\n"
                                                        << AB;
    }
  }
}

TEST(NonlinearEomLinear, ExactJetDerivativesReproduceTheStateSpaceFormOfTheLinearModel) {
  // The Jet derivatives are exact; both sides are then sums of O(100) terms of size up to
  // |A| each computed to round-off (1e-16 relative), two solves of conditioned systems
  // (condition number ~100 for the 13x13 Newton-Euler system): 1e-12 bounds that
  // (measured: at most 5e-15, i.e. 14.3 digits).
  constexpr double kTolerance = 1e-12;
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (const double v : kSpeeds) {
      const Eigen::Matrix<double, 2, 6> AB = linear_rows(bicycle.values, v);
      const Eigen::Matrix<double, 2, 6> J = jet_jacobian(model, v);
      EXPECT_LT(relative_difference(J, AB), kTolerance) << bicycle.name << " at v = " << v << "\neom:\n"
                                                        << J << "\nlinear:\n"
                                                        << AB;
    }
  }
}

}  // namespace
}  // namespace whipple
