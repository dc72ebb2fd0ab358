#include "whipple/animation/body_shapes.hpp"

namespace whipple::animation {

BodyShapes body_shapes(const WhippleModel& model) {
  const ModelGeometry& g = model.geometry();
  BodyShapes shapes;
  shapes.rR = g.rR;
  shapes.rF = g.rF;
  shapes.steer_axis = g.e_B;
  // In H's frame (origin S, on the steer axis): the fork crown A is the foot of the
  // perpendicular from the front hub to the axis; the handlebar's point lies above it (the
  // axis points down).
  const Eigen::Vector3d& Fo = g.p_SFo_H;
  const Eigen::Vector3d A = g.e_B * g.e_B.dot(Fo);
  const Eigen::Vector3d top = A - kHeadTubeLength * g.e_B;
  const Eigen::Vector3d bar(0.0, kHandlebarHalfWidth, 0.0);
  shapes.H_tubes = {{Fo, A}, {A, top}, {top - bar, top + bar}};
  shapes.H_mass_centre = g.p_SHo_H;
  // The same points in B's frame (origin Ro): H's axes are B's at zero steer, and the steer
  // rotation leaves the axis' points in place.
  const Eigen::Vector3d A_B = g.p_RoS_B + A;
  const Eigen::Vector3d top_B = g.p_RoS_B + top;
  shapes.B_mass_centre = g.p_RoBo_B;
  shapes.B_tubes = {{Eigen::Vector3d::Zero(), A_B}, {Eigen::Vector3d::Zero(), g.p_RoBo_B}, {g.p_RoBo_B, top_B}};
  const Eigen::Vector3d hub = Eigen::Vector3d::Zero();
  shapes.R_ellipsoid = inertia_ellipsoid(g.R.I, g.R.m, hub);
  shapes.B_ellipsoid = inertia_ellipsoid(g.B.I, g.B.m, g.p_RoBo_B);
  shapes.H_ellipsoid = inertia_ellipsoid(g.H.I, g.H.m, g.p_SHo_H);
  shapes.F_ellipsoid = inertia_ellipsoid(g.F.I, g.F.m, hub);
  return shapes;
}

}  // namespace whipple::animation
