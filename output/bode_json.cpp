#include "whipple/output/bode_json.hpp"

#include "whipple/output/nonlinear_json.hpp"  // complex_json

namespace whipple::output {
namespace {

Json roots_json(const std::vector<std::complex<double>>& roots) {
  Json list = Json::array();
  for (const std::complex<double>& z : roots) list.push_back(complex_json(z));
  return list;
}

}  // namespace

Json bode_json(const std::string& bicycle, TorqueInput input, ResponseOutput output,
               std::span<const double> frequencies, const std::vector<BodeAnalysis>& analyses) {
  Json document = {{"bicycle", bicycle},
                   {"input", std::string(to_string(input))},
                   {"output", std::string(to_string(output))},
                   {"speeds", Json::array()},
                   {"frequencies", std::vector<double>(frequencies.begin(), frequencies.end())},
                   {"magnitude_db", Json::array()},
                   {"phase_deg", Json::array()},
                   {"numerator", Json::array()},
                   {"denominator", Json::array()},
                   {"zeros", Json::array()},
                   {"poles", Json::array()}};
  for (const BodeAnalysis& a : analyses) {
    document["speeds"].push_back(a.v);
    document["magnitude_db"].push_back(a.response.magnitude_db);
    document["phase_deg"].push_back(a.response.phase_deg);
    document["numerator"].push_back(a.h.numerator);
    document["denominator"].push_back(a.h.denominator);
    document["zeros"].push_back(roots_json(a.zeros));
    document["poles"].push_back(roots_json(a.poles));
  }
  return document;
}

}  // namespace whipple::output
