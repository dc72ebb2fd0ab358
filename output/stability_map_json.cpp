#include "whipple/output/stability_map_json.hpp"

#include <cmath>

namespace whipple::output {
namespace {

Json axis_json(const MapAxis& axis) { return {{"min", axis.min}, {"max", axis.max}, {"step", axis.step}}; }

/// A radius: infinite for straight running (null in the text, inf in Python, as a turn's).
Json radius_json(double radius) { return Json(radius); }

Json eigenvalues_json(const HeldEigenvalues& held) {
  Json list = Json::array();
  for (const std::complex<double>& lambda : held.eigenvalues)
    list.push_back({{"re", lambda.real()}, {"im", lambda.imag()}});
  return list;
}

Json point_json(const BoundaryPoint& p, bool with_omega) {
  Json json = {
      {"v", p.v}, {"phi", p.phi}, {"delta", p.delta}, {"T_delta", p.T_delta}, {"radius", radius_json(p.radius)}};
  if (with_omega) json["omega"] = p.omega;
  return json;
}

Json node_json(const MapNode& node) {
  Json json = {{"v", node.v}, {"phi", node.phi}, {"turn", node.turn.has_value()}};
  if (!node.turn) return json;
  json["delta"] = node.turn->delta;
  json["T_delta"] = node.turn->T_delta;
  json["radius"] = radius_json(node.turn->radius);
  json["largest_real"] = node.largest_real;
  json["stable"] = node.held.stable;
  json["deciding"] = node.deciding_complex ? "complex" : "real";
  json["eigenvalues"] = eigenvalues_json(node.held);
  return json;
}

}  // namespace

const char* held_name(HeldQuantity held) { return held == HeldQuantity::speed ? "speed" : "torque"; }

Json stability_map_json(const std::string& bicycle, const StabilityMap& map, const std::vector<std::string>& figures) {
  Json grid = Json::array();
  for (const MapNode& node : map.grid) grid.push_back(node_json(node));
  Json boundaries = Json::array();
  for (const Boundary& b : map.boundaries) {
    const bool hopf = b.kind == BoundaryKind::hopf;
    Json points = Json::array();
    for (const BoundaryPoint& p : b.points) points.push_back(point_json(p, hopf));
    boundaries.push_back({{"kind", hopf ? "hopf" : "real"}, {"points", std::move(points)}});
  }
  Json meetings = Json::array();
  for (const MeetingPoint& m : map.meeting_points) {
    Json json = {{"kind", m.kind}};
    json.update(point_json(m.point, false));
    meetings.push_back(std::move(json));
  }
  Json top = nullptr;
  if (const std::optional<BoundaryPoint>& p = map.largest_stable_lean) {
    top = {
        {"phi", p->phi}, {"v", p->v}, {"delta", p->delta}, {"T_delta", p->T_delta}, {"radius", radius_json(p->radius)}};
  }
  return {{"bicycle", bicycle},
          {"held", held_name(map.options.held)},
          {"options",
           {{"speed", axis_json(map.options.speed)},
            {"lean", axis_json(map.options.lean)},
            {"boundary_step", map.options.boundary_step}}},
          {"grid", std::move(grid)},
          {"boundaries", std::move(boundaries)},
          {"meeting_points", std::move(meetings)},
          {"largest_stable_lean", std::move(top)},
          {"figures", figures}};
}

}  // namespace whipple::output
