// The 25 design parameters of the Whipple bicycle (Table 1 of Meijaard, Papadopoulos,
// Ruina and Schwab 2007) plus gravity, named after the paper's symbols, SI units.
//
// Frames and signs follow the paper (SAE): x forward towards the front contact Q, y to the
// rider's right, z down; the origin is the rear contact P in the upright reference
// configuration (both wheels on the ground, zero steer). Inertias are the entries of each
// body's inertia tensor about its own mass centre along these axes, in that configuration.
#pragma once

namespace whipple {

struct BicycleParameters {
  double w{};       ///< wheel base: distance from rear contact P to front contact Q [m]
  double c{};       ///< trail: distance Q lies behind the steer axis' ground point [m]
  double lambda{};  ///< steer axis tilt from the upward vertical, pi/2 - head angle [rad]
  double g{};       ///< downward gravitational acceleration [N/kg]

  double rR{};    ///< rear wheel radius [m]
  double mR{};    ///< rear wheel mass [kg]
  double IRxx{};  ///< rear wheel moment of inertia about a diameter (= IRzz) [kg m^2]
  double IRyy{};  ///< rear wheel moment of inertia about its axle [kg m^2]

  double xB{};    ///< rear frame (with rider) mass centre, x [m]
  double zB{};    ///< rear frame (with rider) mass centre, z (negative: above ground) [m]
  double mB{};    ///< rear frame (with rider) mass [kg]
  double IBxx{};  ///< rear frame inertia tensor, xx entry [kg m^2]
  double IByy{};  ///< rear frame inertia tensor, yy entry [kg m^2]
  double IBzz{};  ///< rear frame inertia tensor, zz entry [kg m^2]
  double IBxz{};  ///< rear frame inertia tensor, xz entry (3.1) [kg m^2]

  double xH{};    ///< front frame (fork and handlebar) mass centre, x [m]
  double zH{};    ///< front frame mass centre, z [m]
  double mH{};    ///< front frame mass [kg]
  double IHxx{};  ///< front frame inertia tensor, xx entry [kg m^2]
  double IHyy{};  ///< front frame inertia tensor, yy entry [kg m^2]
  double IHzz{};  ///< front frame inertia tensor, zz entry [kg m^2]
  double IHxz{};  ///< front frame inertia tensor, xz entry (3.1) [kg m^2]

  double rF{};    ///< front wheel radius [m]
  double mF{};    ///< front wheel mass [kg]
  double IFxx{};  ///< front wheel moment of inertia about a diameter (= IFzz) [kg m^2]
  double IFyy{};  ///< front wheel moment of inertia about its axle [kg m^2]

  /// Exact equality, field by field (round trips through files must be exact).
  bool operator==(const BicycleParameters&) const = default;
};

}  // namespace whipple
