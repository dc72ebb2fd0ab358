// The data of an animation page: a run's samples as the page draws them, a JSON document (its
// keys: docs/animation.md, "The page's data"). Each kept sample (page_samples.hpp) gives the
// world transform of each body (scene_pose.hpp: position and unit quaternion x, y, z, w) and
// the two contact points, in N axes, with the readout's quantities; the shapes are those of
// body_shapes.hpp.
#pragma once

#include <string>

#include "whipple/core/parameters.hpp"
#include "whipple/simulation/simulation.hpp"

namespace whipple::animation {

/// Positions are written to kPositionDecimals decimals [m] and quaternions to
/// kQuaternionDecimals: rounding errors of 5e-11 m and of about 1e-12 rad, far inside the
/// 1e-9 to which the page's drawn poses are held to the run (docs/animation.md).
inline constexpr int kPositionDecimals = 10;
inline constexpr int kQuaternionDecimals = 12;

/// What a page shows besides the run.
struct PageOptions {
  /// The inertia ellipsoids (inertia_ellipsoid.hpp) shown when the page opens (the page's
  /// checkbox shows and hides them either way).
  bool ellipsoids = false;
  /// The bicycle at rest (`whipple draw`): the data add "drawing", the points of
  /// rest_drawing.hpp (the steer axis, the trail and wheelbase labelled), and the positions are
  /// written to kRestPositionDecimals.
  bool at_rest = false;
};

/// The positions of a page at rest, to 1e-17 m: the mass centres read back from it are the
/// parameters' to rounding.
inline constexpr int kRestPositionDecimals = 17;

/// The page's data of `run` of the bicycle `parameters` named `bicycle`.
/// @throws InputError when the run has no sample (an input threw at t = 0); NonlinearModelError
///   for parameters the nonlinear model cannot represent.
std::string animation_data(const std::string& bicycle, const BicycleParameters& parameters, const SimulationResult& run,
                           const PageOptions& options = {});

}  // namespace whipple::animation
