// The intermediate quantities and matrix entries of Appendix A of Meijaard, Papadopoulos,
// Ruina and Schwab (2007), (A 1)-(A 27), computed from the 25 design parameters. They are
// exposed one by one because other code needs them: the static normal forces
// (m_T g x_T / w), the gyrostatic coefficients, and the nonlinear model's cross-checks.
// Templated on the scalar (double, or ceres::Jet for derivatives with respect to the
// parameters); the double instantiation is compiled once, in appendix_a.cpp.
#pragma once

#include <cmath>
#include <string>

#include <Eigen/Core>

#include "whipple/common/number_text.hpp"
#include "whipple/common/scalar_value.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameters.hpp"

namespace whipple {

/// Every quantity Appendix A defines, named after the paper's symbols (SI units). Subscripts:
/// T the total system, A the front assembly (front frame H plus front wheel F), R and F the
/// wheels. Moments about the rear contact P unless said otherwise; global axes (SAE).
template <class T>
struct BasicAppendixA {
  T mT{};    ///< (A 1) total mass [kg]
  T xT{};    ///< (A 2) total mass centre, x [m]
  T zT{};    ///< (A 3) total mass centre, z [m]
  T ITxx{};  ///< (A 4) total moment of inertia about the x axis through P [kg m^2]
  T ITxz{};  ///< (A 5) total product of inertia, xz, about P [kg m^2]
  T IRzz{};  ///< (A 6) rear wheel moment about z, = IRxx (axisymmetric) [kg m^2]
  T IFzz{};  ///< (A 6) front wheel moment about z, = IFxx (axisymmetric) [kg m^2]
  T ITzz{};  ///< (A 7) total moment of inertia about the z axis through P [kg m^2]
  T mA{};    ///< (A 8) front assembly mass [kg]
  T xA{};    ///< (A 9) front assembly mass centre, x [m]
  T zA{};    ///< (A 9) front assembly mass centre, z [m]
  T IAxx{};  ///< (A 10) front assembly moment about x through its mass centre [kg m^2]
  T IAxz{};  ///< (A 11) front assembly product of inertia, xz, about its mass centre [kg m^2]
  T IAzz{};  ///< (A 12) front assembly moment about z through its mass centre [kg m^2]
  T uA{};    ///< (A 13) perpendicular distance of the front assembly's mass centre ahead
             ///< of the steer axis [m]
  T IAll{};  ///< (A 14) front assembly moment about the steer axis [kg m^2]
  T IAlx{};  ///< (A 15) front assembly product of inertia, steer axis and x [kg m^2]
  T IAlz{};  ///< (A 16) front assembly product of inertia, steer axis and z [kg m^2]
  T mu{};    ///< (A 17) mechanical trail over wheel base, (c / w) cos(lambda) [-]
  T SR{};    ///< (A 18) rear gyrostatic coefficient IRyy / rR [kg m]
  T SF{};    ///< (A 18) front gyrostatic coefficient IFyy / rF [kg m]
  T ST{};    ///< (A 18) SR + SF [kg m]
  T SA{};    ///< (A 19) static moment mA uA + mu mT xT [kg m]

  Eigen::Matrix<T, 2, 2> M;   ///< (A 20)-(A 21) mass matrix [kg m^2]
  Eigen::Matrix<T, 2, 2> K0;  ///< (A 22)-(A 23) gravity stiffness, multiplies g [kg m]
  Eigen::Matrix<T, 2, 2> K2;  ///< (A 24)-(A 25) speed stiffness, multiplies v^2 [kg]
  Eigen::Matrix<T, 2, 2> C1;  ///< (A 26)-(A 27) "damping", multiplies v [kg m]
};

namespace detail {

// (A 18) S = Iyy / r for one wheel. A zero-radius wheel (the two-mass skate: rR = rF = 0,
// IRyy = IFyy = 0) carries no spin angular momentum, so its S is 0 deliberately rather than
// 0/0. A zero radius with Iyy != 0 would have infinite spin momentum: refused.
template <class T>
T gyrostatic_coefficient(const T& Iyy, const T& r, const char* r_name, const char* Iyy_name) {
  if (r != 0.0) return Iyy / r;
  if (Iyy == 0.0) return T(0.0);
  throw ParameterError("linear model (A 18)", std::string(r_name) + ", " + Iyy_name, ParameterRule::zero_radius_spin,
                       std::string(Iyy_name) + " = " + format_short(value_of(Iyy)));
}

}  // namespace detail

/// Appendix A evaluated for `p` (p.g is not used: g enters (5.3) as a factor of K0).
/// The parameters are expected validated (whipple::validate); the two cases Appendix A
/// divides by zero for are handled explicitly below.
/// @throws ParameterError (zero_radius_spin) for a wheel with r = 0 but Iyy != 0.
template <class T>
BasicAppendixA<T> appendix_a(const BasicBicycleParameters<T>& p) {
  using std::cos;  // ceres::Jet's overloads are found by argument-dependent lookup
  using std::sin;
  const T sl = sin(p.lambda);
  const T cl = cos(p.lambda);
  BasicAppendixA<T> a;
  a.mT = p.mR + p.mB + p.mH + p.mF;                                        // (A 1)
  a.xT = (p.xB * p.mB + p.xH * p.mH + p.w * p.mF) / a.mT;                  // (A 2)
  a.zT = (-p.rR * p.mR + p.zB * p.mB + p.zH * p.mH - p.rF * p.mF) / a.mT;  // (A 3)
  a.ITxx = p.IRxx + p.IBxx + p.IHxx + p.IFxx + p.mR * p.rR * p.rR + p.mB * p.zB * p.zB + p.mH * p.zH * p.zH +
           p.mF * p.rF * p.rF;                                                                              // (A 4)
  a.ITxz = p.IBxz + p.IHxz - p.mB * p.xB * p.zB - p.mH * p.xH * p.zH + p.mF * p.w * p.rF;                   // (A 5)
  a.IRzz = p.IRxx;                                                                                          // (A 6)
  a.IFzz = p.IFxx;                                                                                          // (A 6)
  a.ITzz = a.IRzz + p.IBzz + p.IHzz + a.IFzz + p.mB * p.xB * p.xB + p.mH * p.xH * p.xH + p.mF * p.w * p.w;  // (A 7)
  a.mA = p.mH + p.mF;                                                                                       // (A 8)
  if (a.mA > 0.0) {
    a.xA = (p.xH * p.mH + p.w * p.mF) / a.mA;   // (A 9)
    a.zA = (p.zH * p.mH - p.rF * p.mF) / a.mA;  // (A 9)
  } else {
    // A massless front assembly has no mass centre; every term below that uses (xA, zA) is
    // multiplied by mA, mH or mF = 0, so any point gives the same matrices. Use the front
    // wheel centre (w, -rF) to keep the quantities finite.
    a.xA = p.w;
    a.zA = -p.rF;
  }
  a.IAxx = p.IHxx + p.IFxx + p.mH * (p.zH - a.zA) * (p.zH - a.zA) + p.mF * (p.rF + a.zA) * (p.rF + a.zA);  // (A 10)
  a.IAxz = p.IHxz - p.mH * (p.xH - a.xA) * (p.zH - a.zA) + p.mF * (p.w - a.xA) * (p.rF + a.zA);            // (A 11)
  a.IAzz = p.IHzz + a.IFzz + p.mH * (p.xH - a.xA) * (p.xH - a.xA) + p.mF * (p.w - a.xA) * (p.w - a.xA);    // (A 12)
  a.uA = (a.xA - p.w - p.c) * cl - a.zA * sl;                                                              // (A 13)
  a.IAll = a.mA * a.uA * a.uA + a.IAxx * sl * sl + 2.0 * a.IAxz * sl * cl + a.IAzz * cl * cl;              // (A 14)
  a.IAlx = -a.mA * a.uA * a.zA + a.IAxx * sl + a.IAxz * cl;                                                // (A 15)
  a.IAlz = a.mA * a.uA * a.xA + a.IAxz * sl + a.IAzz * cl;                                                 // (A 16)
  a.mu = (p.c / p.w) * cl;                                                                                 // (A 17)
  a.SR = detail::gyrostatic_coefficient(p.IRyy, p.rR, "rR", "IRyy");                                       // (A 18)
  a.SF = detail::gyrostatic_coefficient(p.IFyy, p.rF, "rF", "IFyy");                                       // (A 18)
  a.ST = a.SR + a.SF;                                                                                      // (A 18)
  a.SA = a.mA * a.uA + a.mu * a.mT * a.xT;                                                                 // (A 19)

  // (A 20): M_phidelta uses I_Txz; the I_Txx printed there is a slip of the text
  // (see the README of the paper's text); the values (6.1) follow from I_Txz.
  const T M_pp = a.ITxx;                                               // (A 20)
  const T M_pd = a.IAlx + a.mu * a.ITxz;                               // (A 20)
  const T M_dd = a.IAll + 2.0 * a.mu * a.IAlz + a.mu * a.mu * a.ITzz;  // (A 20)
  a.M << M_pp, M_pd, M_pd, M_dd;                                       // (A 21)

  const T K0_pp = a.mT * a.zT;         // (A 22)
  const T K0_pd = -a.SA;               // (A 22)
  const T K0_dd = -a.SA * sl;          // (A 22)
  a.K0 << K0_pp, K0_pd, K0_pd, K0_dd;  // (A 23)

  const T K2_pd = ((a.ST - a.mT * a.zT) / p.w) * cl;  // (A 24)
  const T K2_dd = ((a.SA + a.SF * sl) / p.w) * cl;    // (A 24)
  a.K2 << T(0.0), K2_pd, T(0.0), K2_dd;               // (A 25)

  const T C1_pd = a.mu * a.ST + a.SF * cl + (a.ITxz / p.w) * cl - a.mu * a.mT * a.zT;  // (A 26)
  const T C1_dp = -(a.mu * a.ST + a.SF * cl);                                          // (A 26)
  const T C1_dd = (a.IAlz / p.w) * cl + a.mu * (a.SA + (a.ITzz / p.w) * cl);           // (A 26)
  a.C1 << T(0.0), C1_pd, C1_dp, C1_dd;                                                 // (A 27)
  return a;
}

using AppendixA = BasicAppendixA<double>;
extern template AppendixA appendix_a(const BicycleParameters& p);

}  // namespace whipple
