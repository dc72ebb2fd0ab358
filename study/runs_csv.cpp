#include "whipple/study/runs_csv.hpp"

#include "whipple/common/csv.hpp"

namespace whipple::study {

std::string runs_csv(const std::vector<RunRecord>& runs) {
  std::string csv;
  csv += csv_row({"run", "hash", "bicycle", "speed [m/s]", "lean [rad]", "steer [rad]",
                   "lean_rate [rad/s]", "steer_rate [rad/s]", "yaw [rad]", "outcome", "message",
                   "end_time [s]", "final_speed [m/s]", "final_lean [rad]", "final_steer [rad]",
                   "max_abs_lean [rad]", "settling_time [s]", "fall_time [s]", "energy_drift",
                   "holonomic_residual [m]", "nonholonomic_residual [m/s]", "steps",
                   "cpu_seconds [s]"});
  for (const RunRecord& r : runs)
    csv += csv_row({std::to_string(r.run), csv_text(r.hash), csv_text(r.bicycle),
                     csv_number(r.start.v), csv_number(r.start.phi), csv_number(r.start.delta),
                     csv_number(r.start.phi_dot), csv_number(r.start.delta_dot),
                     csv_number(r.start.psi), csv_text(to_string(r.outcome)), csv_text(r.message),
                     csv_number(r.end_time), csv_number(r.final_speed), csv_number(r.final_lean),
                     csv_number(r.final_steer), csv_number(r.max_abs_lean),
                     csv_number(r.settling_time), csv_number(r.fall_time),
                     csv_number(r.energy_drift), csv_number(r.holonomic_residual),
                     csv_number(r.nonholonomic_residual), std::to_string(r.steps),
                     csv_number(r.cpu_seconds)});
  return csv;
}

}  // namespace whipple::study
