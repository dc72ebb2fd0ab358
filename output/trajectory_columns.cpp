#include "whipple/output/trajectory_columns.hpp"

#include <tuple>

#include "whipple/common/csv.hpp"

namespace whipple::output {
namespace {

/// Units of the coordinates and of their rates, by Coordinate.
constexpr const char* kCoordinateUnits[kCoordinateCount] = {"m", "m", "rad", "rad", "rad", "rad", "rad", "rad"};
constexpr const char* kRateUnits[kCoordinateCount] = {"m/s",   "m/s",   "rad/s", "rad/s",
                                                      "rad/s", "rad/s", "rad/s", "rad/s"};

std::vector<TrajectoryColumn> make_columns() {
  using S = const TrajectorySample&;
  std::vector<TrajectoryColumn> columns = {{"t", "s", [](S s, int) { return s.t; }, 0}};
  for (int i = 0; i < kCoordinateCount; ++i)
    columns.push_back({std::string(kCoordinateNames[i]), kCoordinateUnits[i], [](S s, int k) { return s.q[k]; }, i});
  for (int i = 0; i < kCoordinateCount; ++i)
    columns.push_back({std::string(kCoordinateNames[i]) + "_dot", kRateUnits[i], [](S s, int k) { return s.u[k]; }, i});
  constexpr SampleContent state = SampleContent::state, energy = SampleContent::energy,
                          accelerations = SampleContent::accelerations, everything = SampleContent::everything;
  const std::tuple<const char*, const char*, double (*)(S, int), SampleContent> scalars[] = {
      {"v", "m/s", [](S s, int) { return s.v; }, state},
      {"phi_ddot", "rad/s^2", [](S s, int) { return s.phi_ddot; }, accelerations},
      {"delta_ddot", "rad/s^2", [](S s, int) { return s.delta_ddot; }, accelerations},
      {"rear_longitudinal", "N", [](S s, int) { return s.contact.rear.longitudinal; }, everything},
      {"rear_lateral", "N", [](S s, int) { return s.contact.rear.lateral; }, everything},
      {"rear_normal", "N", [](S s, int) { return s.contact.rear.normal; }, everything},
      {"front_longitudinal", "N", [](S s, int) { return s.contact.front.longitudinal; }, everything},
      {"front_lateral", "N", [](S s, int) { return s.contact.front.lateral; }, everything},
      {"front_normal", "N", [](S s, int) { return s.contact.front.normal; }, everything},
      {"kinetic_energy", "J", [](S s, int) { return s.kinetic; }, energy},
      {"potential_energy", "J", [](S s, int) { return s.potential; }, energy},
      {"total_energy", "J", [](S s, int) { return s.total; }, energy},
      {"holonomic_residual", "m", [](S s, int) { return s.holonomic_residual; }, energy},
      {"nonholonomic_residual", "m/s", [](S s, int) { return s.nonholonomic_residual; }, energy},
      {"vertical_velocity_residual", "m/s", [](S s, int) { return s.vertical_velocity_residual; }, energy},
      {"T_phi", "N m", [](S s, int) { return s.inputs.T_phi; }, state},
      {"T_delta", "N m", [](S s, int) { return s.inputs.T_delta; }, state},
      {"T_thetaR", "N m", [](S s, int) { return s.inputs.T_thetaR; }, state}};
  for (const auto& [name, unit, value, content] : scalars) columns.push_back({name, unit, value, 0, content});
  return columns;
}

}  // namespace

const std::vector<TrajectoryColumn>& trajectory_columns() {
  static const std::vector<TrajectoryColumn> columns = make_columns();
  return columns;
}

std::vector<TrajectoryColumn> trajectory_columns(SampleContent content) {
  std::vector<TrajectoryColumn> held;
  for (const TrajectoryColumn& column : trajectory_columns())
    if (column.content <= content) held.push_back(column);
  return held;
}

std::string trajectory_csv(const Trajectory& trajectory) {
  const std::vector<TrajectoryColumn>& columns = trajectory_columns();
  std::string out;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c > 0) out += ',';
    out += columns[c].header();
  }
  out += '\n';
  for (const TrajectorySample& s : trajectory) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c > 0) out += ',';
      out += csv_number(columns[c].of(s));
    }
    out += '\n';
  }
  return out;
}

}  // namespace whipple::output
