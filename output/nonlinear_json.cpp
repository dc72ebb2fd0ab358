#include "whipple/output/nonlinear_json.hpp"

#include <utility>

#include "whipple/common/check.hpp"
#include "whipple/output/linear_json.hpp"

namespace whipple::output {
namespace {

Json coordinates_json(const Vector8<double>& x) {
  Json object = Json::object();
  for (int i = 0; i < kCoordinateCount; ++i) object[std::string(kCoordinateNames[i])] = x[i];
  return object;
}

Json fitted_matrices_json(const FittedLinearModel& fit) {
  return {
      {"M", matrix_json(fit.M)}, {"C1", matrix_json(fit.C1)}, {"K0", matrix_json(fit.K0)}, {"K2", matrix_json(fit.K2)}};
}

}  // namespace

Json eom_json(const EquationsOfMotion<double>& eom) {
  return {{"theta_B", eom.theta_B},
          {"rates", coordinates_json(eom.u)},
          {"accelerations", coordinates_json(eom.u_dot)},
          {"contact_forces", contact_forces_json(eom.contact_forces)}};
}

Json linearization_json(const validation::LinearizationCheck& check) {
  const NumericalLinearization& n = check.numerical;
  Json json = fitted_matrices_json(n.fit);
  Json A = Json::array(), B = Json::array();
  for (const LateralStateSpace& s : n.state_spaces) {
    A.push_back(matrix_json(s.A));
    B.push_back(matrix_json(s.B));
  }
  json["A"] = std::move(A);
  json["B"] = std::move(B);
  const validation::LinearizationDigits& d = check.digits;
  json["digits"] = {{"M", d.M}, {"C1", d.C1}, {"K0", d.K0}, {"K2", d.K2}, {"eigenvalues", d.eigenvalues}};
  json["fit_residual"] = n.fit.relative_residual;
  json["max_coupling_to_ignorable"] = n.max_coupling_to_ignorable;
  return json;
}

Json turn_json(const SteadyTurn& turn, const SpeedHeldStability* speed_held) {
  Json eigenvalues = Json::array();
  for (const std::complex<double>& lambda : speed_held ? speed_held->eigenvalues : turn.stability.eigenvalues)
    eigenvalues.push_back(complex_json(lambda));
  Json json = {{"phi", turn.phi},
               {"delta", turn.delta},
               {"theta_B", turn.theta_B},
               {"v", turn.v},
               {"theta_R_dot", turn.theta_R_dot},
               {"theta_F_dot", turn.theta_F_dot},
               {"psi_dot", turn.psi_dot},
               {"radius", turn.radius},
               {"T_delta", turn.T_delta},
               {"contact_forces", contact_forces_json(turn.contact_forces)},
               {"accelerations",
                {{"phi_ddot", turn.accelerations[0]},
                 {"delta_ddot", turn.accelerations[1]},
                 {"theta_R_ddot", turn.accelerations[2]}}},
               {"family_eigenvalue", complex_json(turn.stability.family_eigenvalue)},
               {"family_alignment", turn.stability.family_alignment},
               {"eigenvalues", std::move(eigenvalues)},
               {"stable", turn.stability.stable},
               {"on_the_ground", turn.on_the_ground}};
  if (speed_held) {
    json.erase("family_eigenvalue");
    json.erase("family_alignment");
    json["T_thetaR"] = speed_held->T_thetaR;
    json["stable"] = speed_held->stable;
  }
  return json;
}

Json turn_search_json(const std::string& bicycle, DifferentiationMethod method, const TurnRequest& request,
                      const TurnSearch& search, std::span<const SpeedHeldStability> speed_held) {
  Json given = Json::object();
  const std::pair<const char*, const std::optional<double>&> quantities[] = {
      {"phi", request.phi}, {"delta", request.delta}, {"v", request.v}, {"T_delta", request.T_delta}};
  for (const auto& [key, value] : quantities)
    if (value) given[key] = *value;
  Json turns = Json::array();
  const bool held_speed = !speed_held.empty();
  WHIPPLE_THROW_UNLESS(!held_speed || speed_held.size() == search.turns.size(),
                       "turn_search_json: one speed-held linearization per turn");
  for (std::size_t k = 0; k < search.turns.size(); ++k)
    turns.push_back(turn_json(search.turns[k], held_speed ? &speed_held[k] : nullptr));
  return {{"bicycle", bicycle},
          {"method", method == DifferentiationMethod::automatic ? "ad" : "fd"},
          {"held", held_speed ? "speed" : "torque"},
          {"given", std::move(given)},
          {"turns", std::move(turns)},
          {"no_turn_reason", search.no_turn_reason}};
}

}  // namespace whipple::output
