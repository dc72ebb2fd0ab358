// The bicycle at rest of `whipple draw` (whipple/animation/rest_drawing.hpp) and the inertia
// ellipsoids (inertia_ellipsoid.hpp): the semi-axes of a diagonal inertia against the hand
// computation of a_i = sqrt(5 (I_j + I_k - I_i) / (2 m)); the benchmark rear frame's ellipsoid
// gives back its inertia tensor; the drawn mass centres, contacts, wheel centres and steer axis
// are the parameters' (Table 1), in rest_drawing and as the page's data places them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>

#include <Eigen/Geometry>

#include "whipple/animation/animation_data.hpp"
#include "whipple/animation/inertia_ellipsoid.hpp"
#include "whipple/animation/rest_drawing.hpp"
#include "whipple/animation/rest_run.hpp"
#include "whipple/core/builtin_bicycles.hpp"

namespace whipple {
namespace {

// The drawn points are sums of a few parameters of order 1 m (q = 0 makes every rotation the
// identity, exactly): rounding of 1e-16 m each, far inside 1e-12 m.
constexpr double kPointTolerance = 1e-12;

void expect_point(const Eigen::Vector3d& got, const Eigen::Vector3d& want, const char* what) {
  EXPECT_LT((got - want).norm(), kPointTolerance) << what << ": " << got.transpose() << " vs " << want.transpose();
}

Eigen::Vector3d json_point(const nlohmann::json& a) {
  return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()};
}

TEST(InertiaEllipsoid, SemiAxesOfADiagonalInertiaAreTheHandComputation) {
  const double m = 6.0;
  const Eigen::Vector3d I(2.0, 3.0, 4.0);  // kg m^2
  const animation::Ellipsoid e = animation::inertia_ellipsoid(I.asDiagonal(), m, Eigen::Vector3d(1, 2, 3));
  // By hand: a_x^2 = 5 (3 + 4 - 2) / 12 = 25/12, a_y^2 = 5 (2 + 4 - 3) / 12 = 15/12,
  // a_z^2 = 5 (2 + 3 - 4) / 12 = 5/12, in the order of increasing moment (x, y, z).
  const Eigen::Vector3d want(std::sqrt(25.0 / 12.0), std::sqrt(15.0 / 12.0), std::sqrt(5.0 / 12.0));
  // The eigensolver of a diagonal matrix returns its entries to rounding: a few 1e-16 relative.
  constexpr double kTolerance = 1e-14;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(e.semi_axes[i], want[i], kTolerance) << i;
    EXPECT_NEAR(std::abs(e.axes(i, i)), 1.0, kTolerance) << "principal axis " << i << " is the frame's";
  }
  EXPECT_NEAR(e.axes.determinant(), 1.0, kTolerance) << "right-handed";
  EXPECT_EQ(e.centre, Eigen::Vector3d(1, 2, 3));
}

TEST(InertiaEllipsoid, TheBenchmarkRearFramesEllipsoidHasItsInertia) {
  const BicycleParameters p = benchmark_bicycle().values;
  Eigen::Matrix3d I;
  I << p.IBxx, 0, p.IBxz, 0, p.IByy, 0, p.IBxz, 0, p.IBzz;  // (3.1)
  const animation::Ellipsoid e = animation::inertia_ellipsoid(I, p.mB, Eigen::Vector3d::Zero());
  // The uniform solid ellipsoid's principal moments m (a_j^2 + a_k^2) / 5, turned back by its axes.
  const Eigen::Vector3d s = e.semi_axes.cwiseProduct(e.semi_axes);
  const Eigen::Vector3d moments(s[1] + s[2], s[0] + s[2], s[0] + s[1]);
  const Eigen::Matrix3d back = e.axes * (p.mB / 5.0 * moments).asDiagonal() * e.axes.transpose();
  // Entries of order 10 kg m^2 through an eigendecomposition: rounding of a few 1e-15.
  EXPECT_LT((back - I).cwiseAbs().maxCoeff(), 1e-12) << back;
}

TEST(RestDrawing, PointsAreTheParameters) {
  for (const ParameterSet& bicycle : {benchmark_bicycle(), simplified_benchmark_bicycle()}) {
    SCOPED_TRACE(bicycle.name);
    const BicycleParameters& p = bicycle.values;
    const animation::RestDrawing d = animation::rest_drawing(WhippleModel(p));
    expect_point(d.B.mass_centre, {p.xB, 0, p.zB}, "B mass centre");
    expect_point(d.H.mass_centre, {p.xH, 0, p.zH}, "H mass centre");
    expect_point(d.R.mass_centre, {0, 0, -p.rR}, "R mass centre");
    expect_point(d.F.mass_centre, {p.w, 0, -p.rF}, "F mass centre");
    expect_point(d.B.ellipsoid.centre, {p.xB, 0, p.zB}, "B ellipsoid centre");
    expect_point(d.H.ellipsoid.centre, {p.xH, 0, p.zH}, "H ellipsoid centre");
    expect_point(d.rear_contact, Eigen::Vector3d::Zero(), "P");
    expect_point(d.front_contact, {p.w, 0, 0}, "Q");
    expect_point(d.steer_axis_ground, {p.w + p.c, 0, 0}, "the steer axis' ground point");
    const Eigen::Vector3d up = (d.steer_axis_ground - d.steer_axis_top).normalized();
    expect_point(up, {std::sin(p.lambda), 0, std::cos(p.lambda)}, "the steer axis' direction (down)");
  }
}

TEST(RestDrawing, ThePagesDataPlacesTheMassCentresAtTheParameters) {
  const BicycleParameters p = benchmark_bicycle().values;
  const nlohmann::json data = nlohmann::json::parse(
      animation::animation_data("benchmark", p, animation::rest_run(), {.ellipsoids = true, .at_rest = true}));
  ASSERT_TRUE(data.contains("drawing"));
  EXPECT_TRUE(data.at("show_ellipsoids").get<bool>());
  // As the page places the mass-centre spheres: the body's transform applied to its shape's point.
  const auto placed = [&](const char* body) -> Eigen::Vector3d {
    const nlohmann::json& a = data.at("samples").at(body);
    const Eigen::Quaterniond q(a.at(6).get<double>(), a.at(3).get<double>(), a.at(4).get<double>(),
                               a.at(5).get<double>());
    const nlohmann::json& c = data.at("shapes").at(body).at("mass_centre");
    return Eigen::Vector3d(a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()) +
           q.normalized().toRotationMatrix() * json_point(c);
  };
  expect_point(placed("B"), {p.xB, 0, p.zB}, "B");
  expect_point(placed("H"), {p.xH, 0, p.zH}, "H");
  const nlohmann::json& drawn = data.at("drawing").at("bodies").at("B").at("mass_centre");
  expect_point(json_point(drawn), {p.xB, 0, p.zB}, "the drawing's B");
}

}  // namespace
}  // namespace whipple
