#include "linear_response.hpp"

#include <unsupported/Eigen/MatrixFunctions>

namespace whipple::validation {

std::vector<Eigen::Vector4d> linear_response(const LinearModel& model, double v, double g, const Eigen::Vector4d& x0,
                                             const std::vector<double>& times) {
  const Eigen::Matrix4d A = state_matrix(model, v, g);
  std::vector<Eigen::Vector4d> out;
  out.reserve(times.size());
  for (const double t : times) out.push_back((A * t).exp() * x0);
  return out;
}

}  // namespace whipple::validation
