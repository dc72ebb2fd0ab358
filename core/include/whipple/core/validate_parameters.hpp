// Physical validity of a parameter set: every set that enters whipple, from any source,
// passes through validate() before anything computes with it.
#pragma once

#include <string_view>

#include "whipple/core/parameter_set.hpp"
#include "whipple/core/parameters.hpp"

namespace whipple {

/// Checks that `p` describes a physically possible Whipple bicycle: every value finite;
/// masses and radii not negative; the inertia tensors of B, H and both wheels (a wheel's
/// is diag(Ixx, Iyy, Ixx), (A 6)) with non-negative principal moments none of which exceeds
/// the sum of the other two (caption of Table 1); a wheel's Iyy <= 2 Ixx; lambda in
/// (-pi/2, pi/2); w > 0; some mass; g >= 0; a wheel of zero radius with Iyy = 0.
/// @param source names the origin of `p` in the error message (a path, "benchmark", ...)
/// @throws ParameterError naming the source, the field and the rule broken
void validate(const BicycleParameters& p, std::string_view source);

/// validate(set.values, source), and every known standard uncertainty finite and >= 0.
/// @throws ParameterError naming the source, the field and the rule broken
void validate(const ParameterSet& set, std::string_view source);

}  // namespace whipple
