#include "nonlinear_figures.hpp"

#include <cmath>

#include "linear_response.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::validation {

std::vector<FigureSpec> section8_figures(const std::filesystem::path& directory, const SimulationResult& run,
                                         double v0) {
  const Trajectory& trajectory = run.trajectory;
  std::vector<double> times;
  for (const TrajectorySample& sample : trajectory) times.push_back(sample.t);
  const BicycleParameters bicycle = benchmark_bicycle().values;
  const TrajectorySample& start = trajectory.front();
  const Eigen::Vector4d x0(start.q[kPhi], start.q[kDelta], start.u[kPhi], start.u[kDelta]);
  const std::vector<Eigen::Vector4d> linear = linear_response(linear_model(bicycle), v0, bicycle.g, x0, times);

  CsvTable rates{{"t [s]", "phi_dot [rad/s]", "delta_dot [rad/s]", "v [m/s]"}, {}};
  CsvTable lean{{"t [s]", "phi nonlinear [rad]", "phi linear [rad]"}, {}};
  CsvTable energy{{"t [s]", "(E - E0) / |E0| [-]"}, {}};
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const TrajectorySample& s = trajectory[k];
    rates.rows.push_back({s.t, s.u[kPhi], s.u[kDelta], s.v});
    lean.rows.push_back({s.t, s.q[kPhi], linear[k][0]});
    energy.rows.push_back({s.t, (s.total - start.total) / std::abs(start.total)});
  }
  write_csv(directory / "figure4.csv", rates);
  write_csv(directory / "lean.csv", lean);
  write_csv(directory / "energy.csv", energy);
  return {{"figure4", "figure4", "Figure 4 redrawn: the section 8 run, nonlinear (IDA)", {"figure4.csv"}, ""},
          {"lean", "lean", "Lean of the section 8 run: nonlinear model and linearized (5.3)", {"lean.csv"}, ""},
          {"energy", "energy", "Energy conservation of the section 8 run", {"energy.csv"}, ""}};
}

}  // namespace whipple::validation
