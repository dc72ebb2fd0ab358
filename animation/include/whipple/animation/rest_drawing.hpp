// The bicycle at rest, as `whipple draw` shows it: upright, straight ahead, with both wheels
// on the ground (the reference configuration of section 3, q = 0), every drawn point in N
// axes (the paper's: x forward, y right, z down; the rear contact P at the origin). The points
// are the body shapes of body_shapes.hpp placed by the transforms of scene_pose.hpp, so that
// the drawing is the one the animation page makes of that pose.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "whipple/animation/body_shapes.hpp"
#include "whipple/animation/inertia_ellipsoid.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple::animation {

/// Each of the four bodies' drawn mass centre and inertia ellipsoid, in N.
struct RestBody {
  Eigen::Vector3d mass_centre;
  Ellipsoid ellipsoid;
};

struct RestDrawing {
  double w{}, c{}, lambda{};           ///< wheelbase, trail [m] and steer axis tilt [rad] (Table 1)
  double rR{}, rF{};                   ///< wheel radii [m]
  Eigen::Vector3d rear_contact;        ///< P: the origin
  Eigen::Vector3d front_contact;       ///< Q: (w, 0, 0)
  Eigen::Vector3d rear_wheel_centre;   ///< (0, 0, -rR)
  Eigen::Vector3d front_wheel_centre;  ///< (w, 0, -rF)
  Eigen::Vector3d steer_axis_ground;   ///< where the steer axis meets the ground: (w + c, 0, 0)
  Eigen::Vector3d steer_axis_top;      ///< the axis drawn up to kSteerAxisOverhang above the handlebar's point
  std::vector<Tube> B_tubes, H_tubes;  ///< the frames' tubes
  RestBody R, B, H, F;
};

/// How far the drawn steer axis reaches above the handlebar's point [m] (a drawing choice).
inline constexpr double kSteerAxisOverhang = 0.15;

RestDrawing rest_drawing(const WhippleModel& model);

}  // namespace whipple::animation
