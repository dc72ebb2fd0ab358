#include "whipple/turns/turn_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/linear/brent.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/turns/turn_equations.hpp"

namespace whipple {
namespace {

/// Straight running: steer within 1e-6 rad of 0 or +-pi, where the velocity terms vanish
/// (a = 0). Closer than that a is below 1e-6 of its size and keeps fewer than 10 of its
/// digits (the rounding of the terms that cancel in it: measured 3e-17 at delta = 0), and a
/// turn there has a radius of over 1000 km.
bool is_straight(double delta) { return std::abs(std::sin(delta)) < 1e-6; }

const char* const kStraightRunning =
    "no steady turn: a steer within 1e-6 rad of 0 or +-pi is straight running, where the speed leaves the "
    "equations (the upright bicycle runs straight at any speed without torque, a leaned one falls); give the "
    "speed";

/// What a zero of the scan is.
enum class ZeroKind { turn, below_zero, overflow, not_a_turn };

/// One angle given with the speed or the torque: the scalar whose zeros in the other angle
/// are the turns, and the unknown that follows at a zero.
class OneAngleSearch {
 public:
  OneAngleSearch(const TurnEquations& equations, const TurnRequest& request, DifferentiationMethod method)
      : equations_(equations), path_(equations), request_(request), method_(method), delta_unknown_(!request.delta) {}

  bool delta_unknown() const { return delta_unknown_; }

  /// (phi, delta) with the unknown angle at x.
  std::pair<double, double> angles(double x) const {
    return delta_unknown_ ? std::pair{*request_.phi, x} : std::pair{x, *request_.delta};
  }

  /// The scalar whose zeros are the turns (turn_equations.hpp).
  double residual(double x) const {
    const auto [phi, delta] = angles(x);
    const TurnCoefficients c = path_.at(phi, delta, torque_needed());
    return request_.T_delta ? torque_turn_residual(c, delta, *request_.T_delta)
                            : speed_turn_residual(c, rear_rate_squared());
  }

  /// The turn at a zero x, if it is one (v^2 >= 0, finite, and the equations hold).
  std::pair<ZeroKind, std::optional<SteadyTurn>> turn_at(double x) const {
    const auto [phi, delta] = angles(x);
    const TurnCoefficients c = path_.at(phi, delta, torque_needed());
    const double rR = equations_.model().geometry().rR;
    double v = request_.v.value_or(0.0), T = request_.T_delta.value_or(0.0);
    if (request_.T_delta) {
      const double s = turn_rear_rate_squared(c, T);
      if (s < 0.0) return {ZeroKind::below_zero, std::nullopt};  // NaN (inf - inf) is an overflow below
      v = rR * std::sqrt(s);
    } else {
      T = turn_steer_torque(c, rear_rate_squared()) + 0.0;  // + 0.0: no -0 torque
    }
    if (!std::isfinite(v) || !std::isfinite(T)) return {ZeroKind::overflow, std::nullopt};
    SteadyTurn turn = steady_turn(equations_.model(), phi, delta, v, T, method_);
    if (!turn_holds(turn, equations_)) return {ZeroKind::not_a_turn, std::nullopt};
    return {ZeroKind::turn, std::move(turn)};
  }

 private:
  bool torque_needed() const { return !request_.T_delta || *request_.T_delta != 0.0; }

  double rear_rate_squared() const {
    const double theta_R_dot = *request_.v / equations_.model().geometry().rR;
    return theta_R_dot * theta_R_dot;
  }

  const TurnEquations& equations_;
  mutable TurnCoefficientsAlongPath path_;  // a cache of the last pitch, not state of the search
  const TurnRequest& request_;
  DifferentiationMethod method_;
  bool delta_unknown_;
};

/// f at x, NaN where the configuration does not exist.
template <class F>
double value_or_nan(F&& f, double x) {
  try {
    return f(x);
  } catch (const NoConfigurationError&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

/// The zeros of f on a scan of n samples offset by half a spacing from the ends (so no
/// sample falls on delta = 0 or the lean limit): [-pi, pi) periodically for the steer,
/// (-pi/2, pi/2) for the lean. Each sign change is refined by Brent's method.
template <class F>
std::vector<double> scan_zeros(F&& f, bool periodic) {
  const int n = periodic ? kSteerScanSamples : kLeanScanSamples;
  const double lower = periodic ? -std::numbers::pi : -std::numbers::pi / 2.0,
               h = (periodic ? 2.0 * std::numbers::pi : std::numbers::pi) / n;
  std::vector<double> x(n), y(n);
  for (int k = 0; k < n; ++k) {
    x[k] = lower + (k + 0.5) * h;
    y[k] = value_or_nan(f, x[k]);
  }
  std::vector<double> zeros;
  const int intervals = periodic ? n : n - 1;
  for (int k = 0; k < intervals; ++k) {
    const int next = (k + 1) % n;
    const double a = x[k], b = next == 0 ? x[0] + 2.0 * std::numbers::pi : x[next];
    if (std::isnan(y[k]) || std::isnan(y[next]) || (y[k] > 0.0) == (y[next] > 0.0)) continue;
    if (y[k] == 0.0) {
      zeros.push_back(a);
      continue;
    }
    try {
      double root = brent_root(f, a, b);
      if (root > std::numbers::pi) root -= 2.0 * std::numbers::pi;
      zeros.push_back(root);
    } catch (const NoConfigurationError&) {
      // the bracket crosses a region with no configuration: no turn there
    } catch (const ComputationError&) {
      // no bracket when evaluated again: an end's pitch changed branch, so no turn of one branch
    }
  }
  std::sort(zeros.begin(), zeros.end());
  return zeros;
}

TurnSearch both_angles(const TurnEquations& equations, double phi, double delta, DifferentiationMethod method) {
  TurnSearch search;
  if (is_straight(delta)) {
    search.no_turn_reason = kStraightRunning;
    return search;
  }
  const TurnCoefficients c = equations.at(phi, delta);
  // [a c] (s, T) = -b, Cramer's rule.
  const auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x[0] * y[1] - x[1] * y[0]; };
  const double det = cross(c.velocity, c.torque);
  const double s = cross(c.torque, c.gravity) / det, T = cross(c.gravity, c.velocity) / det;
  const double rR = equations.model().geometry().rR;
  if (!std::isfinite(s) || !std::isfinite(T)) {
    search.no_turn_reason =
        "no steady turn: this lean and steer need a speed or a steer torque beyond the range "
        "of doubles";
    return search;
  }
  if (!(s >= 0.0)) {
    search.no_turn_reason =
        concat({"no steady turn: this lean and steer need v^2 = ", format_exact(rR * rR * s), " m^2/s^2, below zero"});
    return search;
  }
  SteadyTurn turn = steady_turn(equations.model(), phi, delta, rR * std::sqrt(s), T + 0.0, method);  // + 0.0: no -0
  if (!turn_holds(turn, equations)) {
    search.no_turn_reason =
        "no steady turn: the equations of motion do not hold to rounding at the solution of "
        "this lean and steer";
    return search;
  }
  search.turns.push_back(std::move(turn));
  return search;
}

TurnSearch one_angle(const TurnEquations& equations, const TurnRequest& request, DifferentiationMethod method) {
  TurnSearch search;
  if (request.delta && request.T_delta && is_straight(*request.delta)) {  // a = 0: no scalar to scan
    search.no_turn_reason = kStraightRunning;
    return search;
  }
  const OneAngleSearch equation(equations, request, method);
  const std::vector<double> zeros =
      scan_zeros([&](double x) { return equation.residual(x); }, equation.delta_unknown());
  int below_zero = 0, overflow = 0;
  for (double x : zeros) {
    auto [kind, turn] = equation.turn_at(x);
    if (kind == ZeroKind::turn) search.turns.push_back(std::move(*turn));
    below_zero += kind == ZeroKind::below_zero;
    overflow += kind == ZeroKind::overflow;
  }
  if (!search.turns.empty()) return search;
  const auto solutions = [](int n) {
    return concat({std::to_string(n), n == 1 ? " solution needs" : " solutions need"});
  };
  if (below_zero > 0) {
    search.no_turn_reason = concat({"no steady turn: the equations' ", solutions(below_zero), " v^2 below zero"});
  } else if (overflow > 0) {
    search.no_turn_reason = concat({"no steady turn: the equations' ", solutions(overflow), " a ",
                                    request.T_delta ? "speed" : "steer torque", " beyond the range of doubles"});
  } else {
    search.no_turn_reason = concat(
        {"no steady turn: no ", equation.delta_unknown() ? "steer" : "lean", " in range satisfies the equations"});
  }
  return search;
}

void check_finite(const std::optional<double>& x, const char* name) {
  if (x && !std::isfinite(*x)) throw TurnRequestError(concat({name, " is not finite: ", format_exact(*x)}));
}

}  // namespace

void TurnRequest::validate() const {
  check_finite(phi, "lean phi");
  check_finite(delta, "steer delta");
  check_finite(v, "speed v");
  check_finite(T_delta, "steer torque T_delta");
  const int given = int(phi.has_value()) + int(delta.has_value()) + int(v.has_value()) + int(T_delta.has_value());
  if (given != 2) {
    throw TurnRequestError(
        concat({"a turn is fixed by two of lean, steer, speed and steer torque: ", std::to_string(given), " given"}));
  }
  if (!phi && !delta) {
    throw TurnRequestError(
        "a turn is fixed by its lean or its steer with one other quantity: speed and steer "
        "torque alone leave a family of turns");
  }
  if (phi && !(std::abs(*phi) < std::numbers::pi / 2.0)) {
    throw TurnRequestError(concat({"lean phi = ", format_exact(*phi), " rad: a turn's lean is below pi/2 in size"}));
  }
  if (delta && !(std::abs(*delta) <= std::numbers::pi)) {
    throw TurnRequestError(concat({"steer delta = ", format_exact(*delta), " rad: a steer lies in [-pi, pi]"}));
  }
}

TurnSearch find_turns(const WhippleModel& model, const TurnRequest& request, DifferentiationMethod method) {
  request.validate();
  const TurnEquations equations(model);
  if (request.phi && request.delta) return both_angles(equations, *request.phi, *request.delta, method);
  return one_angle(equations, request, method);
}

}  // namespace whipple
