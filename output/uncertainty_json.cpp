#include "whipple/output/uncertainty_json.hpp"

#include <optional>

namespace whipple::output {
namespace {

Json value_json(const std::optional<uncertainty::FirstOrderValue>& x) {
  return x ? Json{{"value", x->value}, {"sigma", x->sigma}} : Json(nullptr);
}

Json statistics_json(const std::optional<double>& nominal, const uncertainty::SampleStatistics& s) {
  Json out = {{"value", nominal ? Json(*nominal) : Json(nullptr)}, {"count", s.count}};
  out.update({{"mean", s.mean}, {"sigma", s.standard_deviation}, {"quantiles", {s.low, s.high}}});
  return out;
}

Json statistics_json(double nominal, const uncertainty::SampleStatistics& s) {
  return statistics_json(std::optional<double>(nominal), s);
}

}  // namespace

Json speed_uncertainty_json(const std::string& bicycle, const uncertainty::CriticalSpeedUncertainty& speeds) {
  const bool stable_range = speeds.v_w && speeds.v_c && speeds.v_w->value < speeds.v_c->value;
  return {{"bicycle", bicycle},
          {"method", "first order"},
          {"v_d", value_json(speeds.v_d)},
          {"v_w", value_json(speeds.v_w)},
          {"v_c", value_json(speeds.v_c)},
          {"lambda_d", value_json(speeds.lambda_d)},
          {"omega_w", value_json(speeds.omega_w)},
          {"self_stable_range",
           stable_range ? Json::array({value_json(speeds.v_w), value_json(speeds.v_c)}) : Json(nullptr)}};
}

Json eigen_uncertainty_json(const std::string& bicycle,
                            const std::vector<uncertainty::EigenUncertaintyAnalysis>& sweep) {
  Json speeds = Json::array();
  Json eigenvalues = Json::array();
  for (const uncertainty::EigenUncertaintyAnalysis& analysis : sweep) {
    speeds.push_back(analysis.v);
    Json list = Json::array();
    for (const uncertainty::EigenvalueUncertainty& e : analysis.pairs) {
      list.push_back({{"re", {{"value", e.value.real()}, {"sigma", e.sigma_real}}},
                      {"im", {{"value", e.value.imag()}, {"sigma", e.sigma_imag}}},
                      {"mode", std::string(to_string(e.mode))}});
    }
    eigenvalues.push_back(std::move(list));
  }
  return {{"bicycle", bicycle}, {"method", "first order"}, {"speeds", speeds}, {"eigenvalues", eigenvalues}};
}

Json monte_carlo_json(const ParameterSet& bicycle, const uncertainty::MonteCarloOptions& options,
                      const uncertainty::MonteCarloResult& result) {
  const LinearModel model = linear_model(bicycle.values);
  const CriticalSpeeds nominal = critical_speeds(model, bicycle.values.g);
  Json rejections = Json::object();
  for (const auto& [rule, count] : result.rejections) rejections[rule] = count;
  Json out = {{"bicycle", bicycle.name},
              {"method", "Monte Carlo"},
              {"samples", result.samples},
              {"seed", options.seed},
              {"accepted", result.accepted},
              {"rejected", result.rejected},
              {"rejections", rejections},
              {"failed", result.failed},
              {"first_failure", result.failed > 0 ? Json(result.first_failure) : Json(nullptr)},
              {"v_d", statistics_json(nominal.v_d, result.v_d)},
              {"v_w", statistics_json(nominal.v_w, result.v_w)},
              {"v_c", statistics_json(nominal.v_c, result.v_c)}};
  if (options.speeds.empty()) return out;
  const std::vector<EigenAnalysis> nominal_sweep = eigen_sweep(model, options.speeds, bicycle.values.g);
  Json eigenvalues = Json::array();
  for (std::size_t i = 0; i < nominal_sweep.size(); ++i) {
    Json list = Json::array();
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const Eigenpair& pair = nominal_sweep[i].pairs[slot];
      const uncertainty::EigenvalueStatistics& s = result.eigenvalues[i][slot];
      list.push_back({{"value", {{"re", pair.value.real()}, {"im", pair.value.imag()}}},
                      {"mode", std::string(to_string(pair.mode))},
                      {"re", statistics_json(pair.value.real(), s.real)},
                      {"im", statistics_json(pair.value.imag(), s.imag)},
                      {"modes", {{"weave", s.modes[0]}, {"capsize", s.modes[1]}, {"castering", s.modes[2]}}}});
    }
    eigenvalues.push_back(std::move(list));
  }
  out["speeds"] = options.speeds;
  out["eigenvalues"] = std::move(eigenvalues);
  return out;
}

}  // namespace whipple::output
