// The nonlinear model of a loaded bicycle, for the commands that evaluate it directly
// (eom, turn, turns), with the bicycle named in the refusal.
#pragma once

#include "whipple/core/parameter_set.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple::app {

/// The nonlinear model of `bicycle`.
/// @throws NonlinearModelError naming the bicycle when the model cannot represent it (a wheel
///   of zero radius).
WhippleModel nonlinear_model(const ParameterSet& bicycle);

}  // namespace whipple::app
