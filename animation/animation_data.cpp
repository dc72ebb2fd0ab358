#include "whipple/animation/animation_data.hpp"

#include <cmath>
#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "whipple/animation/body_shapes.hpp"
#include "whipple/animation/page_samples.hpp"
#include "whipple/animation/rest_drawing.hpp"
#include "whipple/animation/scene_pose.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/model.hpp"

namespace whipple::animation {
namespace {

/// A JSON array of numbers under construction: `"key":[a,b,...]`.
class NumberArray {
 public:
  explicit NumberArray(int position_decimals = kPositionDecimals) : position_decimals_(position_decimals) {}
  void add(const std::string& number) {
    if (!text_.empty()) text_ += ',';
    text_ += number;
  }
  void add_fixed(double value, int decimals) { add(std::isfinite(value) ? format_fixed(value, decimals) : "null"); }
  void add_vector(const Eigen::Vector3d& p) {
    for (int i = 0; i < 3; ++i) add_fixed(p[i], position_decimals_);
  }
  void add_pose(const BodyPose& pose) {
    add_vector(pose.position);
    const Eigen::Quaterniond q(pose.rotation);
    for (const double c : {q.x(), q.y(), q.z(), q.w()}) add_fixed(c, kQuaternionDecimals);
  }
  void append_to(std::string& out, const char* key) const {
    out += '"';
    out += key;
    out += "\":[";
    out += text_;
    out += ']';
  }

 private:
  int position_decimals_;
  std::string text_;
};

const char* wheel_of(FallEvent event) {
  switch (event) {
    case FallEvent::rear_lift_off:
      return "rear";
    case FallEvent::front_lift_off:
      return "front";
    case FallEvent::lean_limit:
    case FallEvent::none:
      break;
  }
  return "";
}

nlohmann::json vector_json(const Eigen::Vector3d& p) { return {p[0], p[1], p[2]}; }

nlohmann::json tubes_json(const std::vector<Tube>& tubes) {
  nlohmann::json out = nlohmann::json::array();
  for (const Tube& tube : tubes) out.push_back({vector_json(tube.from), vector_json(tube.to)});
  return out;
}

nlohmann::json ellipsoid_json(const Ellipsoid& e) {
  nlohmann::json axes = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) axes.push_back(vector_json(e.axes.col(k)));
  return {{"centre", vector_json(e.centre)}, {"axes", axes}, {"semi_axes", vector_json(e.semi_axes)}};
}

nlohmann::json rest_body_json(const RestBody& body) {
  return {{"mass_centre", vector_json(body.mass_centre)}, {"ellipsoid", ellipsoid_json(body.ellipsoid)}};
}

nlohmann::json drawing_json(const RestDrawing& d) {
  return {{"w", d.w},
          {"c", d.c},
          {"lambda", d.lambda},
          {"rR", d.rR},
          {"rF", d.rF},
          {"rear_contact", vector_json(d.rear_contact)},
          {"front_contact", vector_json(d.front_contact)},
          {"rear_wheel_centre", vector_json(d.rear_wheel_centre)},
          {"front_wheel_centre", vector_json(d.front_wheel_centre)},
          {"steer_axis", {vector_json(d.steer_axis_ground), vector_json(d.steer_axis_top)}},
          {"tubes", {{"B", tubes_json(d.B_tubes)}, {"H", tubes_json(d.H_tubes)}}},
          {"bodies",
           {{"R", rest_body_json(d.R)},
            {"B", rest_body_json(d.B)},
            {"H", rest_body_json(d.H)},
            {"F", rest_body_json(d.F)}}}};
}

}  // namespace

std::string animation_data(const std::string& bicycle, const BicycleParameters& parameters, const SimulationResult& run,
                           const PageOptions& options) {
  const Trajectory& samples = run.trajectory;
  if (samples.empty()) throw InputError("animation page: the run has no sample to show");
  const WhippleModel model(parameters);
  const BodyShapes shapes = body_shapes(model);
  const SimulationSummary& summary = run.summary;
  const std::vector<std::size_t> kept = page_sample_indices(samples.size());

  nlohmann::json head = {{"bicycle", bicycle},
                         {"status",
                          {{"status", to_string(summary.status)},
                           {"fall_event", to_string(summary.fall_event)},
                           {"wheel", wheel_of(summary.fall_event)},
                           {"message", summary.message},
                           {"t_end", samples.back().t}}},
                         {"run_samples", samples.size()},
                         {"stride", kept.size() > 1 ? kept[1] - kept[0] : 1},
                         {"shapes",
                          {{"rR", shapes.rR},
                           {"rF", shapes.rF},
                           {"steer_axis", vector_json(shapes.steer_axis)},
                           {"R", {{"ellipsoid", ellipsoid_json(shapes.R_ellipsoid)}}},
                           {"B",
                            {{"tubes", tubes_json(shapes.B_tubes)},
                             {"mass_centre", vector_json(shapes.B_mass_centre)},
                             {"ellipsoid", ellipsoid_json(shapes.B_ellipsoid)}}},
                           {"H",
                            {{"tubes", tubes_json(shapes.H_tubes)},
                             {"mass_centre", vector_json(shapes.H_mass_centre)},
                             {"ellipsoid", ellipsoid_json(shapes.H_ellipsoid)}}},
                           {"F", {{"ellipsoid", ellipsoid_json(shapes.F_ellipsoid)}}}}},
                         {"show_ellipsoids", options.ellipsoids}};
  if (options.at_rest) head["drawing"] = drawing_json(rest_drawing(model));

  NumberArray t, v, phi, delta, T_delta, drift;
  const int decimals = options.at_rest ? kRestPositionDecimals : kPositionDecimals;
  NumberArray R(decimals), B(decimals), H(decimals), F(decimals), rear(decimals), front(decimals);
  const double E0 = samples.front().total;
  for (const std::size_t i : kept) {
    const TrajectorySample& s = samples[i];
    const ScenePose pose = scene_pose(model, s.q);
    t.add(format_short(s.t));
    v.add(format_significant(s.v, 7));
    phi.add(format_significant(s.q[kPhi], 7));
    delta.add(format_significant(s.q[kDelta], 7));
    T_delta.add(format_significant(s.inputs.T_delta, 7));
    const double relative_drift = (s.total - E0) / std::abs(E0);
    drift.add(std::isfinite(relative_drift) ? format_significant(relative_drift, 3) : "null");
    R.add_pose(pose.R);
    B.add_pose(pose.B);
    H.add_pose(pose.H);
    F.add_pose(pose.F);
    rear.add_vector(pose.rear_contact);
    front.add_vector(pose.front_contact);
  }
  std::string out = head.dump();
  out.pop_back();  // the closing brace: the sample arrays follow
  out += ",\"samples\":{";
  const std::pair<const NumberArray*, const char*> arrays[] = {
      {&t, "t"}, {&v, "v"}, {&phi, "phi"}, {&delta, "delta"}, {&T_delta, "T_delta"},   {&drift, "energy_drift"},
      {&R, "R"}, {&B, "B"}, {&H, "H"},     {&F, "F"},         {&rear, "rear_contact"}, {&front, "front_contact"}};
  for (std::size_t i = 0; i < std::size(arrays); ++i) {
    if (i > 0) out += ',';
    arrays[i].first->append_to(out, arrays[i].second);
  }
  out += "}}";
  return out;
}

}  // namespace whipple::animation
