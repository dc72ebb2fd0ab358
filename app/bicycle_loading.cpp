#include "bicycle_loading.hpp"

#include <iostream>

#include "whipple/common/printable_text.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple::app {

ParameterSet load_command_bicycle(std::string_view spec, bool accept_measured_inertia) {
  const ParameterSet bicycle = [&] {
    try {
      return load_bicycle(spec, {.accept_measured_inertia = accept_measured_inertia});
    } catch (const ParameterError& error) {
      throw with_measured_inertia_hint(error, "--accept-measured-inertia");
    }
  }();
  for (const std::string& warning : waived_inertia_warnings(bicycle, spec, "--accept-measured-inertia"))
    std::cerr << "whipple: warning: " << printable(warning) << "\n";
  return bicycle;
}

}  // namespace whipple::app
