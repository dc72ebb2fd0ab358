// The ground's forces on the wheels as the commands print them (`eom`, `turn`): JSON with
// longitudinal, lateral and normal for each wheel, and a text table of the same.
#pragma once

#include <string>
#include <string_view>

#include "app/json_output.hpp"
#include "whipple/nonlinear/dynamics.hpp"

namespace whipple::app {

/// {"rear": {"longitudinal", "lateral", "normal"}, "front": {...}} [N]
Json contact_forces_json(const ContactForces<double>& forces);

/// A title line and a row per wheel, each line starting with `indent`, the columns where
/// they are without it.
std::string contact_forces_text(const ContactForces<double>& forces, std::string_view indent = "");

}  // namespace whipple::app
