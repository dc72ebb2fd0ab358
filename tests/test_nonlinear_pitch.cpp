// The pitch solve (whipple/nonlinear/pitch.hpp): theta_B from the holonomic constraint that the front
// wheel touches the ground (section 3(b)). Checked against a solve written here from
// Figure 1 alone: Eigen's AngleAxis for the yaw-lean-pitch-steer chain and the closed form of
// the height of a tilted wheel's lowest rim point, hub height + rF sqrt(1 - n_z^2).
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "nonlinear_bicycles.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/pitch.hpp"

namespace whipple {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;

/// Height (N z, down) of the front wheel's lowest rim point at lean phi, pitch theta, steer
/// delta (Figure 1: P at the origin, rear hub above it at rR, the steer axis through the
/// ground point (w + c, 0, 0) tilted back by lambda, the front hub c behind it at height rF).
double front_contact_height(const BicycleParameters& p, double phi, double theta, double delta) {
  const Eigen::Matrix3d R_NB =
      (AngleAxisd(phi, Vector3d::UnitX()) * AngleAxisd(theta, Vector3d::UnitY())).toRotationMatrix();
  const Eigen::Matrix3d R_BH =
      AngleAxisd(delta, Vector3d(std::sin(p.lambda), 0.0, std::cos(p.lambda))).toRotationMatrix();
  const Vector3d rear_hub = AngleAxisd(phi, Vector3d::UnitX()) * Vector3d(0.0, 0.0, -p.rR);
  const Vector3d front_hub = rear_hub + R_NB * (Vector3d(p.w + p.c, 0.0, p.rR) + R_BH * Vector3d(-p.c, 0.0, -p.rF));
  const double n_z = (R_NB * R_BH * Vector3d::UnitY()).z();
  return front_hub.z() + p.rF * std::sqrt(1.0 - n_z * n_z);
}

/// Sign changes of the height on a grid of pitch angles in [-pi, pi], step 1e-3 rad.
struct PitchScan {
  std::optional<double> nearest_bracket_low;  ///< lower end of the sign change nearest 0
};

PitchScan scan_pitch(const BicycleParameters& p, double phi, double delta) {
  constexpr double kStep = 1e-3;
  const int n = static_cast<int>(std::numbers::pi / kStep);
  for (int k = 0; k < n; ++k) {
    for (const double a : {k * kStep, -(k + 1) * kStep}) {
      const double ha = front_contact_height(p, phi, a, delta);
      const double hb = front_contact_height(p, phi, a + kStep, delta);
      if (std::isfinite(ha) && std::isfinite(hb) && (ha < 0.0) != (hb < 0.0)) return {a};
    }
  }
  return {};
}

/// Bisection to the last representable halving, on [a, a + 1e-3] with a sign change.
double bisect_pitch(const BicycleParameters& p, double phi, double delta, double a) {
  double b = a + 1e-3;
  const bool negative_at_a = front_contact_height(p, phi, a, delta) < 0.0;
  for (;;) {
    const double mid = 0.5 * (a + b);
    if (mid == a || mid == b) return mid;
    if ((front_contact_height(p, phi, mid, delta) < 0.0) == negative_at_a) {
      a = mid;
    } else {
      b = mid;
    }
  }
}

TEST(NonlinearPitch, IsZeroUprightForEveryBicycle) {
  // The reference configuration of Table 1 has the front contact on the ground exactly; the
  // pitch found there may differ from 0 only by the round-off of summing the hub heights
  // (~1e-16 m) over a slope of ~w (1 m per rad).
  constexpr double kTolerance = 1e-15;  // [rad]
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    EXPECT_NEAR(solve_pitch(model, 0.0, 0.0), 0.0, kTolerance) << bicycle.name;
    // Position, heading and wheel angles do not move the front contact off the ground.
    EomCoordinates<double> coordinates = test::lean_steer(0.0, 0.0);
    coordinates[kEomXP] = 3.0;
    coordinates[kEomYP] = -2.0;
    coordinates[kEomPsi] = 0.7;
    coordinates[kEomThetaR] = -4.0;
    coordinates[kEomThetaF] = 1.5;
    const EquationsOfMotion<double> eom =
        equations_of_motion(model, coordinates, test::speeds(bicycle.values, 0.0, 0.0, 4.6));
    EXPECT_NEAR(eom.theta_B, 0.0, kTolerance) << bicycle.name;
  }
}

TEST(NonlinearPitch, MatchesAnIndependentBisectionForLeanedSteeredStates) {
  // Both solves end at round-off of the height (~1e-16 m for heights of ~1 m); with the
  // height's slope in pitch at least 0.1 m/rad at these states that is ~1e-15 rad; 1e-14
  // allows for the two formulations' different rounding of sines and products (measured:
  // at most 3.3e-16 rad).
  constexpr double kTolerance = 1e-14;  // [rad]
  for (const ParameterSet& bicycle : test::nonlinear_bicycles()) {
    const WhippleModel model(bicycle.values);
    for (const double phi : {-0.9, -0.4, 0.1, 0.6, 1.0}) {
      for (const double delta : {-1.4, -0.5, 0.2, 0.8, 1.5, 2.5}) {
        const PitchScan scan = scan_pitch(bicycle.values, phi, delta);
        ASSERT_TRUE(scan.nearest_bracket_low) << bicycle.name << " phi " << phi << " delta " << delta;
        const double expected = bisect_pitch(bicycle.values, phi, delta, *scan.nearest_bracket_low);
        EXPECT_NEAR(solve_pitch(model, phi, delta), expected, kTolerance)
            << bicycle.name << " phi " << phi << " delta " << delta;
      }
    }
  }
}

/// The NoConfigurationError message of solve_pitch at (phi, delta), or "" if it solved.
std::string no_configuration_message(const WhippleModel& model, double phi, double delta) {
  try {
    solve_pitch(model, phi, delta);
  } catch (const NoConfigurationError& error) {
    return error.what();
  }
  return "";
}

TEST(NonlinearPitch, NoConfigurationNamesTheInputThatCausesIt) {
  const BicycleParameters p = benchmark_bicycle().values;
  const WhippleModel model(p);
  // Lean at or beyond pi/2: the rear wheel lies flat, whatever the steer.
  for (const double phi : {std::numbers::pi / 2.0, -1.7, 3.0}) {
    EXPECT_NE(no_configuration_message(model, phi, 0.0).find("lean phi"), std::string::npos) << phi;
  }
  // Leaned far over (74 degrees) with the front wheel turned crosswise (103 degrees): the
  // scan confirms that no pitch puts the front wheel on the ground, while the same lean with
  // the wheel straight has one.
  constexpr double kPhi = 1.3, kDelta = 1.8;
  ASSERT_FALSE(scan_pitch(p, kPhi, kDelta).nearest_bracket_low);
  ASSERT_TRUE(scan_pitch(p, kPhi, 0.0).nearest_bracket_low);
  const std::string steer = no_configuration_message(model, kPhi, kDelta);
  EXPECT_NE(steer.find("steer delta"), std::string::npos) << steer;
  EXPECT_NE(steer.find("cannot touch the ground"), std::string::npos) << steer;
  // Non-finite inputs are named too.
  EXPECT_NE(no_configuration_message(model, std::numeric_limits<double>::quiet_NaN(), 0.0).find("lean phi"),
            std::string::npos);
  EXPECT_NE(no_configuration_message(model, 0.0, std::numeric_limits<double>::infinity()).find("steer delta"),
            std::string::npos);
  // The equations of motion pass the error on.
  EXPECT_THROW(equations_of_motion(model, test::lean_steer(kPhi, kDelta), test::speeds(p, 0.0, 0.0, 4.6)),
               NoConfigurationError);
}

}  // namespace
}  // namespace whipple
