// What the animation page draws of each body, in the body's own frame (whipple/nonlinear/
// model.hpp: B at the rear hub Ro, H at the steer axis point S, both with N's axes in the
// upright reference configuration), from the model's geometry (Table 1): the wheels' radii,
// the frames as tubes, the mass centres of B and H. The page builds its meshes from these
// points only and places them by the transforms of scene_pose.hpp.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "whipple/animation/inertia_ellipsoid.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple::animation {

/// A straight tube between two points of a body, in its frame [m].
struct Tube {
  Eigen::Vector3d from;
  Eigen::Vector3d to;
};

/// The frames' tubes run between the rear hub, the mass centre of B, the front hub and two
/// points of the steer axis: its point nearest the front hub (the fork crown, A) and the
/// handlebar's point, kHeadTubeLength above A along the axis.
struct BodyShapes {
  double rR{};                    ///< rear wheel radius [m]
  double rF{};                    ///< front wheel radius [m]
  Eigen::Vector3d steer_axis;     ///< e, unit, down: (sin lambda, 0, cos lambda) in B axes
  std::vector<Tube> B_tubes;      ///< rear frame, from Ro: Ro-A, Ro-Bo, Bo-handlebar point
  std::vector<Tube> H_tubes;      ///< front frame, from S: fork Fo-A, steer tube A-handlebar point, the bar
  Eigen::Vector3d B_mass_centre;  ///< Bo from Ro, B axes: (xB, 0, zB + rR)
  Eigen::Vector3d H_mass_centre;  ///< Ho from S, H axes: (xH - w - c, 0, zH)
  /// Each body's inertia ellipsoid (inertia_ellipsoid.hpp) in its own frame: the wheels' at
  /// their hubs (their inertia diag(Ixx, Iyy, Ixx) is the same in the turned wheel axes), B's
  /// and H's at their mass centres.
  Ellipsoid R_ellipsoid, B_ellipsoid, H_ellipsoid, F_ellipsoid;
};

/// Length of the drawn steer tube above the fork crown [m] (a drawing choice: no parameter of
/// Table 1 gives it).
inline constexpr double kHeadTubeLength = 0.4;
/// Half the width of the drawn handlebar [m] (a drawing choice).
inline constexpr double kHandlebarHalfWidth = 0.25;

BodyShapes body_shapes(const WhippleModel& model);

}  // namespace whipple::animation
