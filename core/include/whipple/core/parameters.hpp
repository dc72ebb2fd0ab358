// The 25 design parameters of the Whipple bicycle (Table 1 of Meijaard, Papadopoulos,
// Ruina and Schwab 2007) plus gravity, named after the paper's symbols, SI units.
//
// Frames and signs follow the paper (SAE): x forward towards the front contact Q, y to the
// rider's right, z down; the origin is the rear contact P in the upright reference
// configuration (both wheels on the ground, zero steer). Inertias are the entries of each
// body's inertia tensor about its own mass centre along these axes, in that configuration.
//
// The struct is templated on the scalar so that the linear model can be evaluated with
// ceres::Jet parameters (derivatives with respect to every parameter, for the propagation of
// their uncertainties); BicycleParameters is the double one everything else uses.
#pragma once

namespace whipple {

template <class T>
struct BasicBicycleParameters {
  T w{};       ///< wheel base: distance from rear contact P to front contact Q [m]
  T c{};       ///< trail: distance Q lies behind the steer axis' ground point [m]
  T lambda{};  ///< steer axis tilt from the upward vertical, pi/2 - head angle [rad]
  T g{};       ///< downward gravitational acceleration [N/kg]

  T rR{};    ///< rear wheel radius [m]
  T mR{};    ///< rear wheel mass [kg]
  T IRxx{};  ///< rear wheel moment of inertia about a diameter (= IRzz) [kg m^2]
  T IRyy{};  ///< rear wheel moment of inertia about its axle [kg m^2]

  T xB{};    ///< rear frame (with rider) mass centre, x [m]
  T zB{};    ///< rear frame (with rider) mass centre, z (negative: above ground) [m]
  T mB{};    ///< rear frame (with rider) mass [kg]
  T IBxx{};  ///< rear frame inertia tensor, xx entry [kg m^2]
  T IByy{};  ///< rear frame inertia tensor, yy entry [kg m^2]
  T IBzz{};  ///< rear frame inertia tensor, zz entry [kg m^2]
  T IBxz{};  ///< rear frame inertia tensor, xz entry (3.1) [kg m^2]

  T xH{};    ///< front frame (fork and handlebar) mass centre, x [m]
  T zH{};    ///< front frame mass centre, z [m]
  T mH{};    ///< front frame mass [kg]
  T IHxx{};  ///< front frame inertia tensor, xx entry [kg m^2]
  T IHyy{};  ///< front frame inertia tensor, yy entry [kg m^2]
  T IHzz{};  ///< front frame inertia tensor, zz entry [kg m^2]
  T IHxz{};  ///< front frame inertia tensor, xz entry (3.1) [kg m^2]

  T rF{};    ///< front wheel radius [m]
  T mF{};    ///< front wheel mass [kg]
  T IFxx{};  ///< front wheel moment of inertia about a diameter (= IFzz) [kg m^2]
  T IFyy{};  ///< front wheel moment of inertia about its axle [kg m^2]

  /// Exact equality, field by field (round trips through files must be exact).
  bool operator==(const BasicBicycleParameters&) const = default;
};

using BicycleParameters = BasicBicycleParameters<double>;

}  // namespace whipple
