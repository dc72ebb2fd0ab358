#include "whipple/nonlinear/constrained_accelerations.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple {

void state_from_independent(const WhippleModel& model, const Vector8<double>& q, const Eigen::Vector3d& u_I,
                            const SpeedPartition& partition, StateOnConstraints& s) {
  s.q = q;
  const LeanSteerRotations<double> joints = lean_steer_rotations(model, q[kPhi], q[kDelta]);
  s.q[kThetaB] = solve_pitch_from(model, joints, q[kPhi], q[kDelta], q[kThetaB]);  // Phi(q) = 0
  tree_geometry(model, s.q, joints, s.tree);  // in place: no copy of the tree state
  s.G = constraint_jacobian(s.tree);
  s.motions.factor(s.G, partition);
  if (!s.motions.regular()) throw NoConfigurationError("the rate split's dependent block of G is singular");
  s.u = s.motions.N() * u_I;  // G u = 0
  s.tree.motion = tree_motion(s.tree.pose, s.u);
}

}  // namespace whipple
