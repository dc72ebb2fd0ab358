// The ground's forces on the wheels as the commands print them as text (`eom`, `turn`): a
// table of longitudinal, lateral and normal for each wheel.
#pragma once

#include <string>
#include <string_view>

#include "whipple/nonlinear/dynamics.hpp"

namespace whipple::app {

/// A title line and a row per wheel, each line starting with `indent`, the columns where
/// they are without it.
std::string contact_forces_text(const ContactForces<double>& forces, std::string_view indent = "");

}  // namespace whipple::app
