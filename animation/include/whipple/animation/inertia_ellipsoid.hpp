// A body's inertia ellipsoid as the pages and figures draw it: the uniform solid ellipsoid
// with the body's mass and inertia tensor about its mass centre (docs/animation.md, "Inertia
// ellipsoids"). A solid ellipsoid of mass m and semi-axes a1, a2, a3 has the principal
// moments I1 = m (a2^2 + a3^2) / 5 and its cyclic permutations, so that
// a_i = sqrt(5 (I_j + I_k - I_i) / (2 m)) along the principal axis of I_i.
#pragma once

#include <Eigen/Core>

namespace whipple::animation {

/// An ellipsoid in some frame: its centre, its principal axes (columns, unit, right-handed)
/// and its semi-axes along them [m].
struct Ellipsoid {
  Eigen::Vector3d centre;
  Eigen::Matrix3d axes;
  Eigen::Vector3d semi_axes;
};

/// The ellipsoid of a uniform solid of `mass` whose inertia tensor about its mass centre
/// `centre` is `inertia` (symmetric, in the frame's axes), principal moments in increasing
/// order. A semi-axis whose I_j + I_k - I_i is negative (a measured body that breaks the
/// triangle inequality, accepted with --accept-measured-inertia) or a massless body is drawn as 0.
Ellipsoid inertia_ellipsoid(const Eigen::Matrix3d& inertia, double mass, const Eigen::Vector3d& centre);

}  // namespace whipple::animation
