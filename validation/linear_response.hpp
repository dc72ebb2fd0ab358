// The linearized model's prediction of a run: x(t) = exp(A t) x(0) for (5.3) without inputs.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "whipple/linear/linear_model.hpp"

namespace whipple::validation {

/// x = (phi, delta, phi', delta') at each of `times` [s] from x0 at t = 0, at speed v
/// [m/s] and gravity g [N/kg].
std::vector<Eigen::Vector4d> linear_response(const LinearModel& model, double v, double g, const Eigen::Vector4d& x0,
                                             const std::vector<double>& times);

}  // namespace whipple::validation
