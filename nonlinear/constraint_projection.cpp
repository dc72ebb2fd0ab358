#include "whipple/nonlinear/constraint_projection.hpp"

#include <cmath>

#include <Eigen/Cholesky>

#include "whipple/nonlinear/dynamics.hpp"

namespace whipple {

void project_onto_constraints(const WhippleModel& model, Vector8<double>& q, Vector8<double>& u) {
  ConstraintJacobian<double> G;
  // Phi is a smooth function of (phi, theta_B, delta) with |grad Phi| of order rR: from a
  // drift of 1e-10 m one Newton step leaves 1e-20 m plus rounding; the second settles the
  // rounding. Both end with G at the final q.
  for (int step = 0; step < 2; ++step) {
    const TreeState<double> geometry = tree_geometry(model, q);
    G = constraint_jacobian(geometry);
    const double Phi = geometry.p_CF[2];
    q -= G.row(0).transpose() * (Phi / G.row(0).squaredNorm());
  }
  // The second step moved q by rounding only, so G is that of the final q.
  const Eigen::Matrix<double, kConstraintCount, 1> Gu = G * u;
  u -= G.transpose() * (G * G.transpose()).ldlt().solve(Gu);
}

}  // namespace whipple
