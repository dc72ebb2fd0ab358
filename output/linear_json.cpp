#include "whipple/output/linear_json.hpp"

#include <optional>

namespace whipple::output {
namespace {

Json optional_json(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }

}  // namespace

Json matrix_json(const Eigen::MatrixXd& m) {
  Json rows = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    Json row = Json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

Json matrices_json(const LinearModel& model) {
  return {{"M", matrix_json(model.M)},
          {"C1", matrix_json(model.C1)},
          {"K0", matrix_json(model.K0)},
          {"K2", matrix_json(model.K2)}};
}

Json eigen_json(const std::string& bicycle, const std::vector<EigenAnalysis>& sweep) {
  Json speeds = Json::array();
  Json eigenvalues = Json::array();
  for (const EigenAnalysis& analysis : sweep) {
    speeds.push_back(analysis.v);
    Json list = Json::array();
    for (const Eigenpair& pair : analysis.pairs) {
      list.push_back(
          {{"re", pair.value.real()}, {"im", pair.value.imag()}, {"mode", std::string(to_string(pair.mode))}});
    }
    eigenvalues.push_back(std::move(list));
  }
  return {{"bicycle", bicycle}, {"speeds", speeds}, {"eigenvalues", eigenvalues}};
}

Json speeds_json(const std::string& bicycle, const CriticalSpeeds& speeds) {
  const auto range = speeds.self_stable_range();
  return {{"bicycle", bicycle},
          {"v_d", optional_json(speeds.v_d)},
          {"v_w", optional_json(speeds.v_w)},
          {"v_c", optional_json(speeds.v_c)},
          {"self_stable_range", range ? Json::array({range->first, range->second}) : Json(nullptr)}};
}

}  // namespace whipple::output
