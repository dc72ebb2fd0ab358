// The linearized lean and steer equations (5.3) of Meijaard et al. (2007),
//   M q'' + v C1 q' + [g K0 + v^2 K2] q = f,  q = (phi, delta), f = (T_phi, T_delta),
// and their first-order state-space form.
#pragma once

#include <Eigen/Core>

#include "whipple/core/parameters.hpp"
#include "whipple/linear/appendix_a.hpp"

namespace whipple {

/// The four constant matrices of (5.3), from Appendix A (scalar T as for BasicAppendixA).
template <class T>
struct BasicLinearModel {
  Eigen::Matrix<T, 2, 2> M;   ///< symmetric mass matrix (A 20)-(A 21) [kg m^2]
  Eigen::Matrix<T, 2, 2> C1;  ///< "damping" matrix (A 26)-(A 27), multiplied by v [kg m]
  Eigen::Matrix<T, 2, 2> K0;  ///< symmetric gravity stiffness (A 22)-(A 23), multiplied by g [kg m]
  Eigen::Matrix<T, 2, 2> K2;  ///< speed stiffness (A 24)-(A 25), multiplied by v^2 [kg]
};

using LinearModel = BasicLinearModel<double>;

/// M, C1, K0 and K2 of (5.3) for `p` (p.g is not used: g is a factor of K0).
/// @throws ParameterError (zero_radius_spin) for a wheel with r = 0 but Iyy != 0.
template <class T>
BasicLinearModel<T> linear_model(const BasicBicycleParameters<T>& p) {
  const BasicAppendixA<T> a = appendix_a(p);
  return {a.M, a.C1, a.K0, a.K2};
}

/// The state matrix A of x' = A x + B u for x = (phi, delta, phi', delta') and
/// u = (T_phi, T_delta), from (5.3): A = [0 I; -M^-1 (g K0 + v^2 K2), -M^-1 v C1].
/// Speed v [m/s] (any sign), gravity g [N/kg]; M must be invertible (it is for any valid
/// parameter set with mass: M is a positive definite kinetic-energy matrix).
Eigen::Matrix4d state_matrix(const LinearModel& model, double v, double g);

/// The input matrix B of x' = A x + B u: B = [0; M^-1].
Eigen::Matrix<double, 4, 2> input_matrix(const LinearModel& model);

}  // namespace whipple
