#include "whipple/simulation/simulation_options.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "whipple/common/number_text.hpp"

namespace whipple {

namespace {

void require_finite(double value, const char* field) {
  if (!std::isfinite(value))
    throw SimulationOptionsError(std::string("simulation option ") + field + " = " + format_exact(value) +
                                 " is not a finite number");
}

void require(bool rule_holds, const char* field, double value, const char* rule) {
  if (!rule_holds)
    throw SimulationOptionsError(std::string("simulation option ") + field + " = " + format_exact(value) + ": " + rule);
}

}  // namespace

const char* to_string(Integrator integrator) {
  switch (integrator) {
    case Integrator::ida:
      return "ida";
    case Integrator::erk:
      return "erk";
  }
  return "unknown";
}

void SimulationOptions::validate() const {
  validate_initial_conditions(initial);
  const std::pair<double, const char*> finite_fields[] = {
      {duration, "duration"}, {output_step, "output_step"}, {fall_limit, "fall_limit"}, {rtol, "rtol"}, {atol, "atol"}};
  for (const auto& [value, field] : finite_fields) require_finite(value, field);

  require(duration > 0.0, "duration", duration, "must be positive");
  require(output_step > 0.0, "output_step", output_step, "must be positive");
  // Keeps the trajectory's memory bounded (1e7 samples is about 2 GB).
  require(duration / output_step <= 1e7, "output_step", output_step, "gives more than 1e7 samples over the duration");
  // Past pi/2 the rear frame is below the ground: no configuration exists.
  require(fall_limit > 0.0 && fall_limit < std::numbers::pi / 2, "fall_limit", fall_limit, "must lie in (0, pi/2) rad");
  // Below 1e-14 the requested accuracy is under the rounding of the residual itself.
  require(rtol >= 1e-14 && rtol <= 0.1, "rtol", rtol, "must lie in [1e-14, 0.1]");
  require(atol > 0.0, "atol", atol, "must be positive");
  require(max_steps >= 1, "max_steps", static_cast<double>(max_steps), "must be at least 1");
  // A run that starts beyond the fall limit has fallen before it begins.
  require(std::abs(initial.phi) < fall_limit, "initial lean phi", initial.phi,
          "must lie inside the fall limit (-fall_limit, fall_limit)");
}

}  // namespace whipple
