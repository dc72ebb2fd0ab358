// The propagated uncertainties as JSON documents (`whipple speeds` and `eigen` with
// --uncertainty or --samples, and --json).
#pragma once

#include <string>
#include <vector>

#include "whipple/core/parameter_set.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/output/json_text.hpp"
#include "whipple/uncertainty/first_order.hpp"
#include "whipple/uncertainty/monte_carlo.hpp"

namespace whipple::output {

/// {"bicycle", "method": "first order", "v_d", "v_w", "v_c", "lambda_d", "omega_w",
/// "self_stable_range": [v_w, v_c]}, each {"value", "sigma"}, null where absent.
Json speed_uncertainty_json(const std::string& bicycle, const uncertainty::CriticalSpeedUncertainty& speeds);

/// {"bicycle", "speeds", "eigenvalues": [[{"re": {"value", "sigma"}, "im": {...}, "mode"} x 4]
/// per speed]}, in the sweep's slot order; an infinite sigma (a double root) is null.
Json eigen_uncertainty_json(const std::string& bicycle,
                            const std::vector<uncertainty::EigenUncertaintyAnalysis>& sweep);

/// {"bicycle", "method": "Monte Carlo", "samples", "seed", "accepted", "rejected",
/// "rejections": {rule: count}, "failed", "first_failure" (its message or null), "v_d", "v_w", "v_c": {"value"
/// (nominal), "count", "mean", "sigma", "quantiles": [2.5 %, 97.5 %]}, and with speeds "speeds", "eigenvalues":
/// [[{"value": {"re", "im"} (nominal), "mode" (nominal), "re": {...}, "im": {...},
/// "modes": {"weave": n, ...}} x 4] per speed]}; the nominal values are those of `bicycle`'s
/// own values, the sample `result` was drawn around.
Json monte_carlo_json(const ParameterSet& bicycle, const uncertainty::MonteCarloOptions& options,
                      const uncertainty::MonteCarloResult& result);

}  // namespace whipple::output
