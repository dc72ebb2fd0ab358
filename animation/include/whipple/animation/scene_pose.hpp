// Where the animation page draws each body at a configuration q: the world transform (N axes,
// the paper's: x forward, z down) of the four bodies of Figure 2 and the two contact points,
// taken from the model's own kinematics (whipple/nonlinear/kinematics.hpp, tree_pose) and
// contact geometry (whipple/nonlinear/contact.hpp), so that the page draws what the model holds.
#pragma once

#include <Eigen/Core>

#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple::animation {

/// A body's frame in N: a point of it fixed in the body and its axes (columns: the body's x,
/// y, z in N components).
struct BodyPose {
  Eigen::Vector3d position;
  Eigen::Matrix3d rotation;
};

/// The drawn bodies at one configuration. The frames are those of whipple/nonlinear/model.hpp:
/// B and R at the rear hub Ro, H at the steer axis point S, F at the front hub Fo; the wheels'
/// axes are their frames' turned about the axle (y) by theta_R and theta_F.
struct ScenePose {
  BodyPose R;                     ///< rear wheel: Ro, R_NB R_y(theta_R)
  BodyPose B;                     ///< rear frame: Ro, R_NB
  BodyPose H;                     ///< front frame: S, R_NH
  BodyPose F;                     ///< front wheel: Fo, R_NH R_y(theta_F)
  Eigen::Vector3d rear_contact;   ///< P, the rear wheel's lowest rim point
  Eigen::Vector3d front_contact;  ///< the front wheel's lowest rim point (contact.hpp)
};

ScenePose scene_pose(const WhippleModel& model, const Vector8<double>& q);

}  // namespace whipple::animation
