#include "whipple/output/modes_json.hpp"

#include "whipple/linear/mode_shape.hpp"
#include "whipple/output/nonlinear_json.hpp"  // complex_json

namespace whipple::output {

Json modes_json(const std::string& bicycle, const std::vector<EigenAnalysis>& sweep) {
  Json speeds = Json::array();
  Json modes = Json::array();
  for (const EigenAnalysis& analysis : sweep) {
    speeds.push_back(analysis.v);
    Json list = Json::array();
    for (const ModeShape& shape : mode_shapes(analysis))
      list.push_back({{"mode", std::string(to_string(shape.mode))},
                      {"eigenvalue", complex_json(shape.value)},
                      {"phi", complex_json(1.0)},
                      {"delta", complex_json(shape.steer)},
                      {"steer_magnitude", shape.steer_magnitude},
                      {"steer_phase_deg", shape.steer_phase_deg}});
    modes.push_back(std::move(list));
  }
  return {{"bicycle", bicycle}, {"speeds", speeds}, {"modes", modes}};
}

}  // namespace whipple::output
