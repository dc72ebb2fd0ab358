#include "edges_json.hpp"

#include <nlohmann/json.hpp>

namespace whipple::study {
namespace {

// Named apart from the other sources' Json types, beside them in a unity batch.
using EdgesJson = nlohmann::json;

Outcome outcome_in(const EdgesJson& edge, const char* key) {
  const std::string name = edge.at(key).get<std::string>();
  const std::optional<Outcome> outcome = outcome_from_string(name);
  if (!outcome) throw std::invalid_argument("unknown outcome \"" + name + "\" in " + key);
  return *outcome;
}

}  // namespace

std::string edges_json(const std::vector<BoundaryEdge>& edges) {
  EdgesJson list = EdgesJson::array();
  for (const BoundaryEdge& e : edges)
    list.push_back(
        {{"low", e.low}, {"high", e.high}, {"at_low", to_string(e.at_low)}, {"at_high", to_string(e.at_high)}});
  return list.dump();
}

std::vector<BoundaryEdge> edges_from_json(const std::string& text) {
  try {
    std::vector<BoundaryEdge> edges;
    for (const EdgesJson& e : EdgesJson::parse(text))
      edges.push_back(
          {e.at("low").get<double>(), e.at("high").get<double>(), outcome_in(e, "at_low"), outcome_in(e, "at_high")});
    return edges;
  } catch (const EdgesJson::exception& error) {
    throw std::invalid_argument(std::string("malformed edges: ") + error.what());
  }
}

}  // namespace whipple::study
