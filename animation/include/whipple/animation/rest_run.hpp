// The bicycle at rest as a run of one sample: t = 0, upright and straight ahead in the
// reference configuration (q = 0, u = 0), so that `whipple draw` makes its page and figures
// from the data of the animation page (animation_data.hpp with PageOptions::at_rest).
#pragma once

#include "whipple/simulation/simulation.hpp"

namespace whipple::animation {

/// The one-sample "run" at rest (the same for every bicycle: q = 0 is upright with both
/// wheels on the ground); its status completed, its message "at rest".
SimulationResult rest_run();

}  // namespace whipple::animation
