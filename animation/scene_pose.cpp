#include "whipple/animation/scene_pose.hpp"

#include <cmath>

#include "whipple/nonlinear/contact.hpp"
#include "whipple/nonlinear/kinematics.hpp"
#include "whipple/nonlinear/rotation.hpp"

namespace whipple::animation {

ScenePose scene_pose(const WhippleModel& model, const Vector8<double>& q) {
  const TreePose<double> tree = tree_pose(model, q);
  ScenePose scene;
  scene.B = {tree.p_Ro, tree.R_NB};
  // theta_R, theta_F: the wheels' rotations relative to B and H about their axles (y), section
  // 3(b)(i).
  scene.R = {tree.p_Ro, times_rotation_y(tree.R_NB, std::cos(q[kThetaR]), std::sin(q[kThetaR]))};
  scene.H = {tree.p_S, tree.R_NH};
  scene.F = {tree.p_Fo, times_rotation_y(tree.R_NH, std::cos(q[kThetaF]), std::sin(q[kThetaF]))};
  scene.rear_contact = tree.p_P;
  scene.front_contact = front_contact_point(model, tree, front_contact_direction(tree.n_F));
  return scene;
}

}  // namespace whipple::animation
