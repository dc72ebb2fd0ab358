#include "whipple/output/turn_families_json.hpp"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace whipple::output {
namespace {

/// The range {min, max} of `member` over turns [begin, end).
Json family_range_json(const std::vector<SteadyTurn>& turns, std::size_t begin, std::size_t end,
                       double SteadyTurn::*member) {
  double min = turns[begin].*member, max = min;
  for (std::size_t i = begin + 1; i < end; ++i) {
    min = std::min(min, turns[i].*member);
    max = std::max(max, turns[i].*member);
  }
  return {{"min", min}, {"max", max}};
}

/// [begin, end) of each run of consecutive stable turns, in order.
std::vector<std::pair<std::size_t, std::size_t>> stable_parts(const std::vector<SteadyTurn>& turns) {
  std::vector<std::pair<std::size_t, std::size_t>> parts;
  for (std::size_t i = 0; i < turns.size(); ++i) {
    if (!turns[i].stability.stable) continue;
    if (!parts.empty() && parts.back().second == i) {
      parts.back().second = i + 1;
    } else {
      parts.emplace_back(i, i + 1);
    }
  }
  return parts;
}

/// The points, and the lean, steer and varying ranges, of turns [begin, end).
Json part_json(const std::vector<SteadyTurn>& turns, std::size_t begin, std::size_t end, const char* key,
               double SteadyTurn::*varying) {
  return {{"points", end - begin},
          {"phi", family_range_json(turns, begin, end, &SteadyTurn::phi)},
          {"delta", family_range_json(turns, begin, end, &SteadyTurn::delta)},
          {key, family_range_json(turns, begin, end, varying)}};
}

}  // namespace

const char* varying_key(const FamilyOptions& options) { return options.speed ? "T_delta" : "v"; }

Json turn_families_json(const std::string& bicycle, const FamilyOptions& options,
                        const std::vector<TurnFamily>& families, const std::vector<std::string>& figures) {
  const char* key = varying_key(options);
  double SteadyTurn::*varying = options.speed ? &SteadyTurn::T_delta : &SteadyTurn::v;
  Json list = Json::array();
  for (std::size_t k = 0; k < families.size(); ++k) {
    const std::vector<SteadyTurn>& turns = families[k].turns;
    Json family = {{"family", k + 1}};
    family.update(part_json(turns, 0, turns.size(), key, varying));
    Json parts = Json::array();
    for (const auto& [begin, end] : stable_parts(turns)) parts.push_back(part_json(turns, begin, end, key, varying));
    family["stable_parts"] = std::move(parts);
    list.push_back(std::move(family));
  }
  const Json given = options.speed ? Json{{"v", *options.speed}} : Json{{"T_delta", 0.0}};
  Json option_json = {{"step", options.step}};
  if (!options.speed) option_json["max_speed"] = options.max_speed;
  return {{"bicycle", bicycle},
          {"given", given},
          {"options", std::move(option_json)},
          {"families", std::move(list)},
          {"figures", figures}};
}

}  // namespace whipple::output
