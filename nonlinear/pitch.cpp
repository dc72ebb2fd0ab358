#include "whipple/nonlinear/pitch.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/nonlinear/contact.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/nonlinear/rotation.hpp"

namespace whipple {
namespace {

/// Phi and dPhi/dtheta_B at (phi, theta_B, delta) for fixed lean and steer, with psi, x_P
/// and y_P at zero (Phi depends on none of them). dPhi/dtheta_B is the z-row of the front
/// contact point's velocity for a unit pitch rate (the envelope argument of contact.hpp).
/// What does not depend on theta_B is computed once: the lean frame and, in B's axes, the
/// front axle and the hub's offset from Ro (the chain of tree_pose in kinematics.cpp).
template <class T>
class PitchResidual {
 public:
  PitchResidual(const WhippleModel& model, const T& phi, const T& delta)
      : PitchResidual(model, lean_steer_rotations(model, phi, delta)) {}

  PitchResidual(const WhippleModel& model, const LeanSteerRotations<T>& joints) : g_(model.geometry()) {
    R_NL_ = joints.R_YL;  // psi = 0
    n_F_B_ = joints.R_BH.col(1);
    p_RoFo_B_ = g_.p_RoS_B.template cast<T>() + joints.R_BH * g_.p_SFo_H.template cast<T>();
    p_Ro_ = -T(g_.rR) * R_NL_.col(2);
  }

  /// std::nullopt where the front axle is vertical (no lowest rim point).
  std::optional<std::pair<T, T>> operator()(const T& theta_B) const {
    using std::cos;
    using std::sin;
    const Matrix3<T> R_NB = times_rotation_y(R_NL_, T(cos(theta_B)), T(sin(theta_B)));
    const Vector3<T> n_F = R_NB * n_F_B_;
    if (!(std::abs(value_of(n_F[2])) < 1.0 - 1e-12)) return std::nullopt;
    const Vector3<T> p_CF = p_Ro_ + R_NB * p_RoFo_B_ + T(g_.rF) * front_contact_direction(n_F).d;
    const Vector3<T> y_L = R_NL_.col(1);
    const T dPhi = y_L[0] * (p_CF[1] - p_Ro_[1]) - y_L[1] * (p_CF[0] - p_Ro_[0]);
    return std::pair<T, T>{p_CF[2], dPhi};
  }

 private:
  const ModelGeometry& g_;
  Matrix3<T> R_NL_;
  Vector3<T> n_F_B_, p_RoFo_B_, p_Ro_;
};

/// Safeguarded Newton (bisection fallback) for Phi(theta) = 0 on a bracket [a, b] with
/// Phi(a) Phi(b) <= 0.
double newton_in_bracket(const PitchResidual<double>& residual, double a, double b, double Phi_a) {
  double theta = 0.5 * (a + b);
  for (int iteration = 0; iteration < 200; ++iteration) {
    const auto r = residual(theta);
    if (!r) {  // vertical front axle inside the bracket: bisect past it
      theta = 0.5 * (a + b);
      continue;
    }
    const auto [Phi, dPhi] = *r;
    if (Phi == 0.0) return theta;
    if ((Phi < 0.0) == (Phi_a < 0.0)) {
      a = theta;
      Phi_a = Phi;
    } else {
      b = theta;
    }
    double next = theta - Phi / dPhi;
    if (!(next > std::min(a, b) && next < std::max(a, b))) next = 0.5 * (a + b);
    const double step = next - theta;
    theta = next;
    // Converged when the step is at round-off of theta (Newton converges quadratically, so
    // the last step bounds the remaining error), or the bracket has closed.
    if (std::abs(step) <= 4e-16 * std::max(1.0, std::abs(theta)) ||
        std::abs(b - a) <= 4e-16 * std::max(1.0, std::abs(theta))) {
      return theta;
    }
  }
  return theta;
}

/// The root nearest theta_B = 0, or std::nullopt if the front wheel cannot touch the ground
/// for any pitch in [-pi, pi].
std::optional<double> find_pitch(const WhippleModel& model, double phi, double delta) {
  const PitchResidual<double> residual(model, phi, delta);
  const auto r0 = residual(0.0);
  if (!r0) return std::nullopt;
  if (r0->first == 0.0) return 0.0;
  const double downhill = (r0->first / r0->second > 0.0) ? -1.0 : 1.0;
  constexpr double h = 0.05;  // bracket march step [rad], far below the root spacing (~pi)
  constexpr double pi = 3.14159265358979323846;
  for (const double direction : {downhill, -downhill}) {
    double a = 0.0, Phi_a = r0->first;
    for (double theta = direction * h; std::abs(theta) <= pi; theta += direction * h) {
      const auto r = residual(theta);
      if (!r) break;
      if ((r->first < 0.0) != (Phi_a < 0.0)) {
        return newton_in_bracket(residual, a, theta, Phi_a);
      }
      a = theta;
      Phi_a = r->first;
    }
  }
  return std::nullopt;
}

std::string angle_text(double x) { return concat({format_exact(x), " rad"}); }

}  // namespace

double solve_pitch(const WhippleModel& model, double phi, double delta) {
  if (!std::isfinite(phi)) {
    throw NoConfigurationError("lean phi = " + angle_text(phi) + " is not finite");
  }
  if (!std::isfinite(delta)) {
    throw NoConfigurationError("steer delta = " + angle_text(delta) + " is not finite");
  }
  // The rear wheel stands on its rim only while its plane is not flat on the ground.
  if (!(std::cos(phi) > 0.0)) {
    throw NoConfigurationError("lean phi = " + angle_text(phi) +
                               ": the rear wheel lies flat, |phi| must be below pi/2");
  }
  if (const auto theta = find_pitch(model, phi, delta)) return *theta;
  if (find_pitch(model, phi, 0.0)) {
    throw NoConfigurationError("steer delta = " + angle_text(delta) +
                               ": the front wheel cannot touch the ground at lean phi = " + angle_text(phi));
  }
  throw NoConfigurationError("lean phi = " + angle_text(phi) +
                             ": the front wheel cannot touch the ground at any steer");
}

double solve_pitch_from(const WhippleModel& model, double phi, double delta, double theta_guess) {
  return solve_pitch_from(model, lean_steer_rotations(model, phi, delta), phi, delta, theta_guess);
}

double solve_pitch_from(const WhippleModel& model, const LeanSteerRotations<double>& joints, double phi, double delta,
                        double theta_guess) {
  double theta = theta_guess;
  const PitchResidual<double> residual(model, joints);
  for (int iteration = 0; iteration < 6 && std::isfinite(theta); ++iteration) {
    const auto r = residual(theta);
    if (!r) break;
    const double step = r->first / r->second;
    theta -= step;
    // Quadratic convergence: the error left after a step of 1e-9 rad is of order
    // (Phi'' / 2 Phi') 1e-18, far below round-off (Phi' and Phi'' are wheelbase-sized).
    if (std::abs(step) <= 1e-9) {
      // A root far from the guess may be another branch: the global solve decides.
      if (std::abs(theta - theta_guess) < 0.25) return theta;
      break;
    }
  }
  return solve_pitch(model, phi, delta);
}

template <class T>
T solve_pitch(const WhippleModel& model, const T& phi, const T& delta) {
  const T theta_0(solve_pitch(model, value_of(phi), value_of(delta)));
  const auto r = PitchResidual<T>(model, phi, delta)(theta_0);  // exists: solved above
  return theta_0 - (r->first - T(value_of(r->first))) / r->second;
}

WHIPPLE_FOR_EACH_JET(WHIPPLE_PITCH_INSTANTIATIONS, )

}  // namespace whipple
