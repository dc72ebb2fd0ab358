// The bicycle of a command's --bicycle and --accept-measured-inertia: loaded and validated,
// the waived inertias reported on stderr (stdout carries the command's output).
#pragma once

#include <string_view>

#include "whipple/core/parameter_set.hpp"

namespace whipple::app {

/// load_bicycle(spec), with the triangle inequality of principal moments waived when
/// `accept_measured_inertia` (ValidationOptions): then one warning line on stderr for each
/// body that breaks it (inertia_violations). Without the waiver, a refusal for that
/// inequality names --accept-measured-inertia.
/// @throws ParameterError as load_bicycle
ParameterSet load_command_bicycle(std::string_view spec, bool accept_measured_inertia);

}  // namespace whipple::app
