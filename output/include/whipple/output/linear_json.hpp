// The linearized model's results as JSON documents (`whipple matrices`, `eigen`, `speeds`
// with --json; the Python module's dictionaries).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/output/json_text.hpp"

namespace whipple::output {

/// [[m00, m01], [m10, m11], ...]: a matrix by rows.
Json matrix_json(const Eigen::MatrixXd& m);

/// {"M", "C1", "K0", "K2"}, each by rows.
Json matrices_json(const LinearModel& model);

/// {"bicycle", "speeds": [v...], "eigenvalues": [[{"re", "im", "mode"} x 4] per speed]}, the
/// eigenvalues in the sweep's slot order.
Json eigen_json(const std::string& bicycle, const std::vector<EigenAnalysis>& sweep);

/// {"bicycle", "v_d", "v_w", "v_c", "self_stable_range": [v_w, v_c]}, null where absent.
Json speeds_json(const std::string& bicycle, const CriticalSpeeds& speeds);

}  // namespace whipple::output
