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

/// The page's data of `run` of the bicycle `parameters` named `bicycle`.
/// @throws InputError when the run has no sample (an input threw at t = 0); NonlinearModelError
///   for parameters the nonlinear model cannot represent.
std::string animation_data(const std::string& bicycle, const BicycleParameters& parameters,
                           const SimulationResult& run);

}  // namespace whipple::animation
