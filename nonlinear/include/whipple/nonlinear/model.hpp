// WhippleModel: the fixed geometry and mass distribution of the four bodies of the
// Whipple bicycle (section 3, Figures 1-2), computed once from the 25 parameters of Table 1
// so that the templated kinematics and dynamics only combine precomputed constants with
// the coordinates.
//
// Frames: N ground; B rear frame (origin at the rear hub Ro, axes those of N in the upright
// reference configuration q = 0); H front frame (origin on the steer axis at its ground point
// S of the reference configuration, axes those of B at delta = 0); R, F the wheels, whose
// inertia (axisymmetric) is constant in B and H axes respectively.
#pragma once

#include <Eigen/Core>

#include "whipple/core/parameters.hpp"

namespace whipple {

/// One rigid body's mass and its inertia tensor about its mass centre, in the axes of the
/// frame it is expressed in (B for the rear wheel and rear frame, H for the front ones).
struct RigidBodyInertia {
  double m{};         ///< mass [kg]
  Eigen::Matrix3d I;  ///< inertia tensor about the mass centre [kg m^2]
};

/// The precomputed constants the kinematics and dynamics use (section 3, Table 1).
struct ModelGeometry {
  double rR{};  ///< rear wheel radius [m]
  double rF{};  ///< front wheel radius [m]
  double g{};   ///< gravity, along N z (down) [N/kg]
  double mT{};  ///< total mass mR + mB + mH + mF, (A 1) [kg]

  RigidBodyInertia R;  ///< rear wheel: diag(IRxx, IRyy, IRxx), in B axes
  RigidBodyInertia B;  ///< rear frame with rider: I_B of (3.1), in B axes
  RigidBodyInertia H;  ///< front frame: I_H of (3.1), in H axes
  RigidBodyInertia F;  ///< front wheel: diag(IFxx, IFyy, IFxx), in H axes

  Eigen::Vector3d p_RoBo_B;   ///< rear hub -> rear frame mass centre, B axes: (xB, 0, zB + rR)
  Eigen::Vector3d p_RoS_B;    ///< rear hub -> steer axis point S, B axes: (w + c, 0, rR)
  Eigen::Vector3d p_SHo_H;    ///< S -> front frame mass centre, H axes: (xH - w - c, 0, zH)
  Eigen::Vector3d p_SFo_H;    ///< S -> front hub, H axes: (-c, 0, -rF)
  Eigen::Vector3d e_B;        ///< steer axis unit vector, down: (sin lambda, 0, cos lambda)
  Eigen::Matrix3d e_eT_B;     ///< e e^T, for the Rodrigues steer rotation
  Eigen::Matrix3d e_cross_B;  ///< the cross-product matrix [e]x
};

/// The nonlinear Whipple bicycle built from one parameter set.
class WhippleModel {
 public:
  /// Builds the model from `p` (SI units, paper symbols).
  /// @throws NonlinearModelError if a value is not finite, a wheel radius is not positive
  ///   ("the nonlinear model needs wheels of positive radius: rR = 0"), a mass or inertia is
  ///   negative, or the total mass is zero.
  explicit WhippleModel(const BicycleParameters& p);

  /// The parameters the model was built from.
  const BicycleParameters& parameters() const { return parameters_; }
  /// The precomputed geometry and inertias.
  const ModelGeometry& geometry() const { return geometry_; }

 private:
  BicycleParameters parameters_;
  ModelGeometry geometry_;
};

}  // namespace whipple
