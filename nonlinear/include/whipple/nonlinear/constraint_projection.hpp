// Projection of a state onto the constraint manifold Phi(q) = 0, G(q) u = 0 (contact.hpp).
// The DAE that IDA integrates (dae_residual.hpp) holds the constraints only to its
// Newton tolerance (about rtol times the size of the terms), and an output time between two
// steps is an interpolant; the outputs are therefore projected, by the minimum-norm
// (Euclidean) corrections, so that every reported state satisfies the constraints to
// rounding. The corrections are of the size of the integration error, so the projection
// does not change the accuracy of the trajectory; IDA's own state is left untouched.
#pragma once

#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple {

/// Moves q to Phi(q) = 0 by Gauss-Newton steps along Phi_q (the holonomic row of G), then
/// u to G(q) u = 0 by u -= G^T (G G^T)^-1 G u. Needs G of full row rank (it has rank 5
/// wherever the front axle is not vertical).
void project_onto_constraints(const WhippleModel& model, Vector8<double>& q, Vector8<double>& u);

}  // namespace whipple
