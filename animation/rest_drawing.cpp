#include "whipple/animation/rest_drawing.hpp"

#include "whipple/animation/scene_pose.hpp"
#include "whipple/nonlinear/coordinates.hpp"

namespace whipple::animation {
namespace {

Eigen::Vector3d placed(const BodyPose& pose, const Eigen::Vector3d& p) { return pose.position + pose.rotation * p; }

std::vector<Tube> placed(const BodyPose& pose, const std::vector<Tube>& tubes) {
  std::vector<Tube> out;
  for (const Tube& tube : tubes) out.push_back({placed(pose, tube.from), placed(pose, tube.to)});
  return out;
}

RestBody placed(const BodyPose& pose, const Eigen::Vector3d& mass_centre, const Ellipsoid& ellipsoid) {
  return {placed(pose, mass_centre),
          {placed(pose, ellipsoid.centre), pose.rotation * ellipsoid.axes, ellipsoid.semi_axes}};
}

}  // namespace

RestDrawing rest_drawing(const WhippleModel& model) {
  const BicycleParameters& p = model.parameters();
  const BodyShapes shapes = body_shapes(model);
  const ScenePose pose = scene_pose(model, Vector8<double>::Zero());  // the reference configuration
  RestDrawing out;
  out.w = p.w;
  out.c = p.c;
  out.lambda = p.lambda;
  out.rR = shapes.rR;
  out.rF = shapes.rF;
  out.rear_contact = pose.rear_contact;
  out.front_contact = pose.front_contact;
  out.rear_wheel_centre = pose.R.position;
  out.front_wheel_centre = pose.F.position;
  out.steer_axis_ground = pose.H.position;  // S, the axis' ground point in this configuration
  const Eigen::Vector3d& handlebar_point = shapes.H_tubes[1].to;
  out.steer_axis_top = placed(pose.H, handlebar_point - kSteerAxisOverhang * shapes.steer_axis);
  out.B_tubes = placed(pose.B, shapes.B_tubes);
  out.H_tubes = placed(pose.H, shapes.H_tubes);
  const Eigen::Vector3d hub = Eigen::Vector3d::Zero();
  out.R = placed(pose.R, hub, shapes.R_ellipsoid);
  out.B = placed(pose.B, shapes.B_mass_centre, shapes.B_ellipsoid);
  out.H = placed(pose.H, shapes.H_mass_centre, shapes.H_ellipsoid);
  out.F = placed(pose.F, hub, shapes.F_ellipsoid);
  return out;
}

}  // namespace whipple::animation
