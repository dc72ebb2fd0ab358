// The columns of a simulated trajectory, in the order of `whipple simulate --csv` and of the
// Python module's result: t, the eight coordinates, their rates, v, the lean and steer
// accelerations, the contact forces, the energies, the constraint residuals and, last, the
// torques applied (so that a reader of the columns before them by position reads the same
// columns with or without inputs).
#pragma once

#include <string>
#include <vector>

#include "whipple/simulation/trajectory.hpp"

namespace whipple::output {

struct TrajectoryColumn {
  std::string name;  ///< "t", "phi", "phi_dot", "rear_normal", ...
  std::string unit;  ///< "s", "rad", "N", ...
  double (*value)(const TrajectorySample&, int index);
  int index;  ///< the coordinate of a coordinate's or rate's column
  /// The least sample content that computes it (a sample of less holds 0 there).
  SampleContent content = SampleContent::state;

  /// The column's value in `sample`.
  double of(const TrajectorySample& sample) const { return value(sample, index); }
  /// "name [unit]", the CSV header.
  std::string header() const { return name + " [" + unit + "]"; }
};

/// Every column, in order.
const std::vector<TrajectoryColumn>& trajectory_columns();

/// The columns that samples of `content` hold, in order.
std::vector<TrajectoryColumn> trajectory_columns(SampleContent content);

/// The trajectory as CSV: the headers, then a row per sample, 17 significant digits.
std::string trajectory_csv(const Trajectory& trajectory);

}  // namespace whipple::output
