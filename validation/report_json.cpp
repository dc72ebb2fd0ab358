#include "whipple/validation/report_json.hpp"

#include <nlohmann/json.hpp>

namespace whipple::validation {

std::string report_json(const Report& report) {
  using Json = nlohmann::ordered_json;
  Json sections = Json::array();
  for (const Section& section : report.sections) {
    Json checks = Json::array();
    for (const Check& c : section.checks) {
      // nlohmann writes NaN as null, and the shortest text that reads back as the same double.
      checks.push_back({{"quantity", c.quantity},
                        {"paper", c.paper ? Json(*c.paper) : Json(nullptr)},
                        {"whipple", c.whipple},
                        {"digits", c.digits},
                        {"threshold", c.threshold},
                        {"pass", c.pass}});
    }
    sections.push_back({{"name", section.name}, {"note", section.note}, {"pass", section.pass()}, {"checks", checks}});
  }
  const Json document{{"whipple_version", report.whipple_version},
                      {"commit", report.commit},
                      {"date", report.date},
                      {"pass", report.pass()},
                      {"sections", sections},
                      {"figures", report.figures},
                      {"animation_page", report.animation_page},
                      {"animation_page_missing", report.animation_page_missing},
                      {"notes", report.notes}};
  return document.dump(2) + "\n";
}

}  // namespace whipple::validation
