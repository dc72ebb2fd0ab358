#include "whipple/study/run_columns.hpp"

#include <utility>

namespace whipple::study {
namespace {

using R = const RunRecord&;

std::vector<RunColumn> make_columns() {
  std::vector<RunColumn> columns = {{"run", "", [](R r) { return RunCell(r.run); }},
                                    {"hash", "", [](R r) { return RunCell(r.hash); }},
                                    {"bicycle", "", [](R r) { return RunCell(r.bicycle); }}};
  // The start, by the quantities' names and units in descriptions.
  const std::pair<StartQuantity, RunCell (*)(R)> start[] = {
      {StartQuantity::speed, [](R r) { return RunCell(r.start.v); }},
      {StartQuantity::lean, [](R r) { return RunCell(r.start.phi); }},
      {StartQuantity::steer, [](R r) { return RunCell(r.start.delta); }},
      {StartQuantity::lean_rate, [](R r) { return RunCell(r.start.phi_dot); }},
      {StartQuantity::steer_rate, [](R r) { return RunCell(r.start.delta_dot); }},
      {StartQuantity::yaw, [](R r) { return RunCell(r.start.psi); }}};
  for (const auto& [quantity, value] : start) columns.push_back({to_string(quantity), unit_of(quantity), value});
  const std::vector<RunColumn> rest = {
      {"outcome", "", [](R r) { return RunCell(std::string(to_string(r.outcome))); }},
      {"message", "", [](R r) { return RunCell(r.message); }},
      {"end_time", "s", [](R r) { return RunCell(r.end_time); }},
      {"final_speed", "m/s", [](R r) { return RunCell(r.final_speed); }},
      {"final_lean", "rad", [](R r) { return RunCell(r.final_lean); }},
      {"final_steer", "rad", [](R r) { return RunCell(r.final_steer); }},
      {"max_abs_lean", "rad", [](R r) { return RunCell(r.max_abs_lean); }},
      {"decided_time", "s", [](R r) { return RunCell(r.decided_time); }},
      {"fall_time", "s", [](R r) { return RunCell(r.fall_time); }},
      {"energy_drift", "", [](R r) { return RunCell(r.energy_drift); }},
      {"holonomic_residual", "m", [](R r) { return RunCell(r.holonomic_residual); }},
      {"nonholonomic_residual", "m/s", [](R r) { return RunCell(r.nonholonomic_residual); }},
      {"steps", "", [](R r) { return RunCell(r.steps); }},
      {"cpu_seconds", "s", [](R r) { return RunCell(r.cpu_seconds); }}};
  columns.insert(columns.end(), rest.begin(), rest.end());
  return columns;
}

}  // namespace

const std::vector<RunColumn>& run_columns() {
  static const std::vector<RunColumn> columns = make_columns();
  return columns;
}

}  // namespace whipple::study
