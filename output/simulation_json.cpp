#include "whipple/output/simulation_json.hpp"

namespace whipple::output {
namespace {

Json force_json(const WheelContactForce<double>& F) {
  return {{"longitudinal", F.longitudinal}, {"lateral", F.lateral}, {"normal", F.normal}};
}

}  // namespace

Json complex_json(std::complex<double> z) { return {{"re", z.real()}, {"im", z.imag()}}; }

Json contact_forces_json(const ContactForces<double>& forces) {
  return {{"rear", force_json(forces.rear)}, {"front", force_json(forces.front)}};
}

Json sample_json(const TrajectorySample& s) {
  Json json = {{"t", s.t}};
  for (int i = 0; i < kCoordinateCount; ++i) json[std::string(kCoordinateNames[i])] = s.q[i];
  for (int i = 0; i < kCoordinateCount; ++i) json[std::string(kCoordinateNames[i]) + "_dot"] = s.u[i];
  json["v"] = s.v;
  json["phi_ddot"] = s.phi_ddot;
  json["delta_ddot"] = s.delta_ddot;
  json["inputs"] = {{"T_phi", s.inputs.T_phi}, {"T_delta", s.inputs.T_delta}, {"T_thetaR", s.inputs.T_thetaR}};
  json["contact_forces"] = contact_forces_json(s.contact);
  json["energy"] = {{"kinetic", s.kinetic}, {"potential", s.potential}, {"total", s.total}};
  json["residuals"] = {{"holonomic", s.holonomic_residual},
                       {"nonholonomic", s.nonholonomic_residual},
                       {"vertical_velocity", s.vertical_velocity_residual}};
  return json;
}

Json simulation_json(const std::string& bicycle, const SimulationSummary& s) {
  return {
      {"bicycle", bicycle},
      {"status", to_string(s.status)},
      {"message", s.message},
      {"integrator", to_string(s.integrator)},
      {"t_end", s.t_end},
      {"steps", s.steps},
      {"split_changes", s.split_changes},
      {"note", s.note},
      {"initial", sample_json(s.initial)},
      {"final", sample_json(s.final)},
      {"energy",
       {{"initial", s.energy.initial}, {"final", s.energy.final}, {"max_relative_drift", s.energy.max_relative_drift}}},
      {"max_holonomic_residual", s.max_holonomic_residual},
      {"max_nonholonomic_residual", s.max_nonholonomic_residual},
      {"max_integrator_holonomic_residual", s.max_integrator_holonomic_residual},
      {"max_integrator_nonholonomic_residual", s.max_integrator_nonholonomic_residual},
      {"cpu_seconds", s.cpu_seconds}};
}

}  // namespace whipple::output
