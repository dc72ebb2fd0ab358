// The mode shapes of (5.3) as a JSON document (`whipple modes --json`; the Python module's
// whipple.modes).
#pragma once

#include <string>
#include <vector>

#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/output/json_text.hpp"

namespace whipple::output {

/// {"bicycle", "speeds": [v...], "modes": [[{"mode", "eigenvalue": {"re", "im"}, "phi":
/// {"re": 1, "im": 0}, "delta": {"re", "im"}, "steer_magnitude", "steer_phase_deg"} x 4] per
/// speed]}, the eigenvalues in the sweep's slot order (that of `eigen`), the eigenvector
/// (phi, delta) scaled to phi = 1 (whipple/linear/mode_shape.hpp).
/// @throws ComputationError as mode_shapes.
Json modes_json(const std::string& bicycle, const std::vector<EigenAnalysis>& sweep);

}  // namespace whipple::output
