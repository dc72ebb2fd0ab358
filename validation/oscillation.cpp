#include "oscillation.hpp"

#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/linear/brent.hpp"

namespace whipple::validation {

std::vector<double> lean_rate_upcrossings(const Trajectory& trajectory, double t_from) {
  std::vector<double> times;
  for (std::size_t k = 1; k < trajectory.size(); ++k) {
    const TrajectorySample& a = trajectory[k - 1];
    const TrajectorySample& b = trajectory[k];
    if (a.t < t_from || !(a.u[kPhi] < 0.0 && b.u[kPhi] >= 0.0)) continue;
    const double h = b.t - a.t;
    // Hermite basis on s in [0, 1]: values phi_dot, slopes phi_ddot h at both ends.
    const auto phi_dot = [&](double s) {
      const double s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * a.u[kPhi] + (s3 - 2 * s2 + s) * h * a.phi_ddot + (3 * s2 - 2 * s3) * b.u[kPhi] +
             (s3 - s2) * h * b.phi_ddot;
    };
    times.push_back(a.t + h * brent_root(phi_dot, 0.0, 1.0));
  }
  return times;
}

double lean_rate_period(const Trajectory& trajectory, double t_from) {
  const std::vector<double> times = lean_rate_upcrossings(trajectory, t_from);
  if (times.size() < 2) {
    throw ComputationError(concat({"fewer than two up-crossings of the lean rate after t = ", format_short(t_from),
                                   " s: no lean period to read off"}));
  }
  return (times.back() - times.front()) / static_cast<double>(times.size() - 1);
}

}  // namespace whipple::validation
