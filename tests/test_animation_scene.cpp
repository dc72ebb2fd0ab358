// The animation page's data (whipple/animation/animation_data.hpp) against the model: at 20
// times of the section 8 run and of a run that falls, the drawn contact points and wheel
// centres, read back from the page's data, are the model's own (whipple/nonlinear/
// kinematics.hpp, contact.hpp), and each drawn wheel touches the ground at its contact; the
// samples a page keeps (page_samples.hpp).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "test_simulation_support.hpp"
#include "whipple/animation/animation_data.hpp"
#include "whipple/animation/page_samples.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/nonlinear/contact.hpp"
#include "whipple/nonlinear/kinematics.hpp"

namespace whipple {
namespace {

// The page's data rounds positions to kPositionDecimals = 10 decimals (5e-11 m) and
// quaternions to 12 (a rotation error of about 1e-12 rad, which moves a rim point 0.35 m from
// the hub by under 1e-12 m): 1e-9 m holds what is drawn to the model with room for both.
constexpr double kDrawnTolerance = 1e-9;

Eigen::Vector3d animation_point(const nlohmann::json& a, std::size_t i, std::size_t stride, std::size_t offset = 0) {
  return {a.at(stride * i + offset).get<double>(), a.at(stride * i + offset + 1).get<double>(),
          a.at(stride * i + offset + 2).get<double>()};
}

Eigen::Matrix3d animation_rotation(const nlohmann::json& a, std::size_t i) {
  const Eigen::Quaterniond q(a.at(7 * i + 6).get<double>(), a.at(7 * i + 3).get<double>(),
                             a.at(7 * i + 4).get<double>(), a.at(7 * i + 5).get<double>());
  return q.normalized().toRotationMatrix();
}

/// The drawn wheel (centre c, axes M, radius r) touches the ground at `contact`: the contact
/// lies on its rim (at distance r from the hub, in the wheel's plane) and on the ground.
void expect_on_drawn_rim(const Eigen::Vector3d& c, const Eigen::Matrix3d& M, double r, const Eigen::Vector3d& contact,
                         const std::string& where) {
  EXPECT_NEAR((contact - c).norm(), r, kDrawnTolerance) << where;
  EXPECT_NEAR((contact - c).dot(M.col(1)), 0.0, kDrawnTolerance) << where;  // the axle is the wheel's y
  // The holonomic constraint holds to 1e-12 m at every sample (test_simulation_section8).
  EXPECT_NEAR(contact.z(), 0.0, kDrawnTolerance) << where;
}

void expect_drawn_points_are_the_models(const SimulationResult& run) {
  const BicycleParameters& parameters = benchmark_bicycle().values;
  const nlohmann::json data = nlohmann::json::parse(animation::animation_data("benchmark", parameters, run));
  const nlohmann::json& samples = data.at("samples");
  ASSERT_EQ(samples.at("t").size(), run.trajectory.size()) << "short runs are kept whole";
  const WhippleModel model(parameters);
  const std::size_t count = run.trajectory.size();
  for (int k = 0; k < 20; ++k) {
    const std::size_t i = k * (count - 1) / 19;  // the first sample to the last, the event of a fall
    const TrajectorySample& s = run.trajectory[i];
    const std::string where = "t = " + std::to_string(s.t);
    ASSERT_EQ(samples.at("t").at(i).get<double>(), s.t) << where;
    const TreePose<double> tree = tree_pose(model, s.q);
    const Eigen::Vector3d front = front_contact_point(model, tree, front_contact_direction(tree.n_F));
    const Eigen::Vector3d rear_contact = animation_point(samples.at("rear_contact"), i, 3);
    const Eigen::Vector3d front_contact = animation_point(samples.at("front_contact"), i, 3);
    const Eigen::Vector3d rear_centre = animation_point(samples.at("R"), i, 7);
    const Eigen::Vector3d front_centre = animation_point(samples.at("F"), i, 7);
    EXPECT_LT((rear_contact - tree.p_P).norm(), kDrawnTolerance) << where;
    EXPECT_LT((front_contact - front).norm(), kDrawnTolerance) << where;
    EXPECT_LT((rear_centre - tree.p_Ro).norm(), kDrawnTolerance) << where;
    EXPECT_LT((front_centre - tree.p_Fo).norm(), kDrawnTolerance) << where;
    expect_on_drawn_rim(rear_centre, animation_rotation(samples.at("R"), i), model.geometry().rR, rear_contact,
                        "rear, " + where);
    expect_on_drawn_rim(front_centre, animation_rotation(samples.at("F"), i), model.geometry().rF, front_contact,
                        "front, " + where);
  }
}

TEST(AnimationScene, DrawnPointsAreTheModelsInTheSection8Run) {
  const SimulationResult run = simulate(test::section8_options());
  ASSERT_EQ(run.summary.status, SimulationStatus::completed) << run.summary.message;
  expect_drawn_points_are_the_models(run);
}

TEST(AnimationScene, DrawnPointsAreTheModelsInARunThatFalls) {
  SimulationOptions options;  // section 8's push at 1 m/s: the front wheel lifts off within 3 s
  options.initial.v = 1.0;
  options.duration = 3.0;
  const SimulationResult run = simulate(options);
  ASSERT_EQ(run.summary.status, SimulationStatus::fell) << run.summary.message;
  expect_drawn_points_are_the_models(run);
  const nlohmann::json data =
      nlohmann::json::parse(animation::animation_data("benchmark", benchmark_bicycle().values, run));
  EXPECT_EQ(data.at("status").at("status"), "fell");
  EXPECT_EQ(data.at("status").at("fall_event"), "front_lift_off");
  EXPECT_EQ(data.at("status").at("wheel"), "front");
  EXPECT_EQ(data.at("status").at("t_end").get<double>(), run.trajectory.back().t);
}

TEST(AnimationScene, PagesKeepEveryKthSampleAndTheLast) {
  using animation::page_sample_indices;
  EXPECT_EQ(page_sample_indices(501).size(), 501u);
  EXPECT_EQ(page_sample_indices(animation::kMaxPageSamples).size(), animation::kMaxPageSamples);
  for (const std::size_t count : {6002u, 6003u, 12001u, 100001u}) {
    const std::vector<std::size_t> kept = page_sample_indices(count);
    EXPECT_LE(kept.size(), animation::kMaxPageSamples) << count;
    EXPECT_EQ(kept.front(), 0u) << count;
    EXPECT_EQ(kept.back(), count - 1) << count;
    const std::size_t stride = kept[1] - kept[0];
    for (std::size_t j = 1; j + 1 < kept.size(); ++j) EXPECT_EQ(kept[j] - kept[j - 1], stride) << count;
    // The least stride: one less would keep too many.
    EXPECT_GT((count - 2) / (stride - 1) + 2, animation::kMaxPageSamples) << count;
  }
  EXPECT_EQ(page_sample_indices(1), std::vector<std::size_t>{0});
  EXPECT_TRUE(page_sample_indices(0).empty());
}

}  // namespace
}  // namespace whipple
