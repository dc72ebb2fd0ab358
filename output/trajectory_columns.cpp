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
  const std::tuple<const char*, const char*, double (*)(S, int)> scalars[] = {
      {"v", "m/s", [](S s, int) { return s.v; }},
      {"phi_ddot", "rad/s^2", [](S s, int) { return s.phi_ddot; }},
      {"delta_ddot", "rad/s^2", [](S s, int) { return s.delta_ddot; }},
      {"rear_longitudinal", "N", [](S s, int) { return s.contact.rear.longitudinal; }},
      {"rear_lateral", "N", [](S s, int) { return s.contact.rear.lateral; }},
      {"rear_normal", "N", [](S s, int) { return s.contact.rear.normal; }},
      {"front_longitudinal", "N", [](S s, int) { return s.contact.front.longitudinal; }},
      {"front_lateral", "N", [](S s, int) { return s.contact.front.lateral; }},
      {"front_normal", "N", [](S s, int) { return s.contact.front.normal; }},
      {"kinetic_energy", "J", [](S s, int) { return s.kinetic; }},
      {"potential_energy", "J", [](S s, int) { return s.potential; }},
      {"total_energy", "J", [](S s, int) { return s.total; }},
      {"holonomic_residual", "m", [](S s, int) { return s.holonomic_residual; }},
      {"nonholonomic_residual", "m/s", [](S s, int) { return s.nonholonomic_residual; }},
      {"vertical_velocity_residual", "m/s", [](S s, int) { return s.vertical_velocity_residual; }},
      {"T_phi", "N m", [](S s, int) { return s.inputs.T_phi; }},
      {"T_delta", "N m", [](S s, int) { return s.inputs.T_delta; }},
      {"T_thetaR", "N m", [](S s, int) { return s.inputs.T_thetaR; }}};
  for (const auto& [name, unit, value] : scalars) columns.push_back({name, unit, value, 0});
  return columns;
}

}  // namespace

const std::vector<TrajectoryColumn>& trajectory_columns() {
  static const std::vector<TrajectoryColumn> columns = make_columns();
  return columns;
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
