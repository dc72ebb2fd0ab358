#include "animation_output.hpp"

#include "usage_error.hpp"
#include "whipple/animation/animation_page.hpp"
#include "whipple/common/concat.hpp"

namespace whipple::app {

void write_command_animation(const std::string& path, const ParameterSet& bicycle, const SimulationResult& run) {
  try {
    animation::write_animation_page(path, bicycle.name, bicycle.values, run);
  } catch (const InputError& error) {
    throw UsageError(concat({"--animation: ", error.what()}));
  }
}

}  // namespace whipple::app
