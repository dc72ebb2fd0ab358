// The transfer functions of (5.3) as a JSON document (`whipple bode --json`; the Python
// module's whipple.bode).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "whipple/linear/transfer_function.hpp"
#include "whipple/output/json_text.hpp"

namespace whipple::output {

/// {"bicycle", "input", "output", "speeds": [v...], "frequencies": [omega...] [rad/s],
/// "magnitude_db" and "phase_deg": [[one per frequency] per speed], "numerator" and
/// "denominator": [[coefficients, highest power of s first] per speed], "zeros" and "poles":
/// [[{"re", "im"}...] per speed] (the poles in the slot order of `eigen`).
Json bode_json(const std::string& bicycle, TorqueInput input, ResponseOutput output,
               std::span<const double> frequencies, const std::vector<BodeAnalysis>& analyses);

}  // namespace whipple::output
