#include "whipple/turns/turn_families.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/linear/brent.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/turns/turn_equations.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A point of the (phi, delta) plane; delta unwrapped along a curve (the functions are
/// 2 pi periodic in it).
struct PlanePoint {
  double phi, delta;
};

PlanePoint operator+(PlanePoint p, PlanePoint q) { return {p.phi + q.phi, p.delta + q.delta}; }
PlanePoint operator*(double s, PlanePoint p) { return {s * p.phi, s * p.delta}; }
double distance(PlanePoint p, PlanePoint q) { return std::hypot(p.phi - q.phi, p.delta - q.delta); }

double wrapped_steer(double delta) {
  const double d = std::remainder(delta, 2.0 * kPi);  // in [-pi, pi]
  return d == -kPi ? kPi : d;
}

/// The scalar whose zero curves are the families, and the turn at a point of them.
class FamilyEquation {
 public:
  FamilyEquation(const WhippleModel& model, const FamilyOptions& options)
      : equations_(model), path_(equations_), options_(options) {}

  double operator()(PlanePoint p) const {
    if (!(std::abs(p.phi) < kPi / 2.0)) return kNaN;
    try {
      const TurnCoefficients c = path_.at(p.phi, p.delta, options_.speed.has_value());
      return options_.speed ? speed_turn_residual(c, rear_rate_squared()) : torque_turn_residual(c, p.delta, 0.0);
    } catch (const NoConfigurationError&) {
      return kNaN;
    }
  }

  /// The turn at a point of a curve, if it is one within the options' range.
  std::optional<SteadyTurn> turn_at(PlanePoint p) const {
    const double delta = wrapped_steer(p.delta);
    const TurnCoefficients c = path_.at(p.phi, delta, options_.speed.has_value());
    const double rR = equations_.model().geometry().rR;
    if (options_.speed) {
      return steady_turn(equations_.model(), p.phi, delta, *options_.speed, turn_steer_torque(c, rear_rate_squared()));
    }
    const double s = turn_rear_rate_squared(c, 0.0);
    if (!(s >= 0.0) || !(rR * std::sqrt(s) <= options_.max_speed)) return std::nullopt;
    return steady_turn(equations_.model(), p.phi, delta, rR * std::sqrt(s), 0.0);
  }

 private:
  double rear_rate_squared() const {
    const double theta_R_dot = *options_.speed / equations_.model().geometry().rR;
    return theta_R_dot * theta_R_dot;
  }

  TurnEquations equations_;
  mutable TurnCoefficientsAlongPath path_;  // a cache of the last pitch, not state of the equation
  const FamilyOptions& options_;
};

/// The seed grid: F at nodes (phi_i, delta_j), offset by half a spacing from the lean limits
/// and from delta = 0 and pi (where the hands-free function is 0 / 0), and the points traced
/// so far by cell of the same spacing, periodic in delta.
class SeedGrid {
 public:
  SeedGrid(const FamilyEquation& F, const FamilyOptions& options)
      : rows_(options.lean_lines), columns_(options.steer_lines),
        dphi_(kPi / rows_), ddelta_(2.0 * kPi / columns_), values_(rows_ * columns_), traced_(rows_ * columns_) {
    for (int i = 0; i < rows_; ++i) {
      for (int j = 0; j < columns_; ++j) values_[i * columns_ + j] = F(node(i, j));
    }
  }

  int rows() const { return rows_; }
  int columns() const { return columns_; }
  PlanePoint node(int i, int j) const { return {-kPi / 2.0 + (i + 0.5) * dphi_, -kPi + (j + 0.5) * ddelta_}; }
  double value(int i, int j) const { return values_[i * columns_ + (j % columns_)]; }

  /// Records a point of curve `curve` in the cell that holds it.
  void visit(PlanePoint p, int curve) {
    if (const std::optional<int> k = cell(p)) traced_[*k].push_back({p, curve});
  }
  /// Whether a point of a curve other than `curve` lies within r of p (r below a cell's size).
  bool near_traced(PlanePoint p, double r, int curve = -1) const {
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const std::optional<int> k = cell({p.phi + di * dphi_, p.delta + dj * ddelta_});
        if (!k) continue;
        for (const auto& [q, other] : traced_[*k]) {
          if (other != curve && std::hypot(p.phi - q.phi, std::remainder(p.delta - q.delta, 2.0 * kPi)) < r) {
            return true;
          }
        }
      }
    }
    return false;
  }

 private:
  std::optional<int> cell(PlanePoint p) const {
    const int i = static_cast<int>(std::floor((p.phi + kPi / 2.0) / dphi_));
    const int j = static_cast<int>(std::floor((wrapped_steer(p.delta) + kPi) / ddelta_));
    if (i < 0 || i >= rows_) return std::nullopt;
    return i * columns_ + ((j % columns_) + columns_) % columns_;
  }

  int rows_, columns_;
  double dphi_, ddelta_;
  std::vector<double> values_;
  std::vector<std::vector<std::pair<PlanePoint, int>>> traced_;  ///< points and their curves, by cell
};

bool sign_change(double a, double b) {
  return !std::isnan(a) && !std::isnan(b) && (a > 0.0) != (b > 0.0);
}

/// The zero of F on the segment from p to q (a bracket), or nullopt.
std::optional<PlanePoint> zero_on_segment(const FamilyEquation& F, PlanePoint p, PlanePoint q) {
  const PlanePoint d{q.phi - p.phi, q.delta - p.delta};
  const auto along = [&](double t) { return F(p + t * d); };
  if (!sign_change(along(0.0), along(1.0))) return std::nullopt;
  const auto safe = [&](double t) {
    const double y = along(t);
    return std::isnan(y) ? 0.0 : y;  // a hole inside the bracket: Brent stops there, rejected below
  };
  const double t = brent_root(safe, 0.0, 1.0);
  if (std::isnan(along(t))) return std::nullopt;
  return p + t * d;
}

/// The unit tangent of the zero curve at p, from the gradient by central differences.
std::optional<PlanePoint> tangent_at(const FamilyEquation& F, PlanePoint p) {
  constexpr double h = 1e-6;  // rad: the curve's curvature radius is at least 1e-3 rad here
  const double g_phi = (F({p.phi + h, p.delta}) - F({p.phi - h, p.delta})) / (2.0 * h);
  const double g_delta = (F({p.phi, p.delta + h}) - F({p.phi, p.delta - h})) / (2.0 * h);
  const double norm = std::hypot(g_phi, g_delta);
  if (!(norm > 0.0) || !std::isfinite(norm)) return std::nullopt;
  return PlanePoint{-g_delta / norm, g_phi / norm};
}

/// One step of the continuation from p along the unit tangent t: the predictor p + h t,
/// corrected onto the curve along the normal within +-h, the nearest zero to the predictor.
std::optional<PlanePoint> next_point(const FamilyEquation& F, PlanePoint p, PlanePoint t, double h) {
  const PlanePoint predictor = p + h * t, normal{-t.delta, t.phi};
  const double offsets[] = {0.0, 0.5, -0.5, 1.0, -1.0};
  for (int k = 1; k < 5; ++k) {
    // Brackets from the predictor outwards: [0, 0.5], [-0.5, 0], [0.5, 1], [-1, -0.5] of h.
    const double near = k <= 2 ? 0.0 : offsets[k - 2], far = offsets[k];
    if (auto zero = zero_on_segment(F, predictor + (near * h) * normal, predictor + (far * h) * normal)) return zero;
  }
  return std::nullopt;
}

/// Curve `curve` through the seed in one direction, without the seed; `closed` when it comes
/// back to the seed. It stops where it meets a curve traced before (where two curves cross,
/// the corrector may also have changed over to the other).
std::vector<PlanePoint> trace_one_way(const FamilyEquation& F, SeedGrid& grid, int curve, PlanePoint seed,
                                      PlanePoint t, double step, bool& closed) {
  constexpr int kMaxPoints = 200000;  // a curve of the range's perimeter many times over
  constexpr int kHalvings = 4;        // the step shrinks to 1/16 where the curve bends sharply
  std::vector<PlanePoint> points;
  PlanePoint p = seed;
  while (static_cast<int>(points.size()) < kMaxPoints) {
    std::optional<PlanePoint> q;
    for (int halving = 0; halving <= kHalvings && !q; ++halving) {
      const double h = std::ldexp(step, -halving);
      q = next_point(F, p, t, h);
      // A corrector that lands far from the predictor has jumped to another curve.
      if (q && !(distance(*q, p) > 0.25 * h && distance(*q, p) < 2.0 * h)) q.reset();
    }
    if (!q) break;
    const double length = distance(*q, p);
    t = {(q->phi - p.phi) / length, (q->delta - p.delta) / length};  // secant predictor
    p = *q;
    if (grid.near_traced(p, 0.5 * step, curve)) break;
    grid.visit(p, curve);
    if (points.size() > 2 && std::abs(p.phi - seed.phi) < step &&
        std::abs(std::remainder(p.delta - seed.delta, 2.0 * kPi)) < step) {
      closed = true;
      break;
    }
    points.push_back(p);
  }
  return points;
}

/// The whole curve through a seed, in order.
std::vector<PlanePoint> trace_curve(const FamilyEquation& F, SeedGrid& grid, int curve, PlanePoint seed,
                                    double step) {
  const std::optional<PlanePoint> t = tangent_at(F, seed);
  if (!t) return {seed};
  bool closed = false;
  std::vector<PlanePoint> forward = trace_one_way(F, grid, curve, seed, *t, step, closed);
  std::vector<PlanePoint> points;
  if (!closed) {
    bool unused = false;
    points = trace_one_way(F, grid, curve, seed, -1.0 * *t, step, unused);
    std::reverse(points.begin(), points.end());
  }
  points.push_back(seed);
  points.insert(points.end(), forward.begin(), forward.end());
  return points;
}

/// The pieces of a curve that are turns in range.
void add_families(const FamilyEquation& F, const std::vector<PlanePoint>& curve, std::vector<TurnFamily>& families) {
  TurnFamily family;
  for (const PlanePoint& p : curve) {
    std::optional<SteadyTurn> turn;
    try {
      turn = F.turn_at(p);
    } catch (const NoConfigurationError&) {
    }
    if (turn) {
      family.turns.push_back(*turn);
    } else if (!family.turns.empty()) {
      families.push_back(std::move(family));
      family = {};
    }
  }
  if (!family.turns.empty()) families.push_back(std::move(family));
}

}  // namespace

void FamilyOptions::validate() const {
  if (speed && !std::isfinite(*speed)) throw TurnRequestError(concat({"speed v is not finite: ", format_exact(*speed)}));
  if (!(step > 0.0 && step <= 0.1)) throw TurnRequestError(concat({"step = ", format_exact(step), " rad: must lie in (0, 0.1]"}));
  if (!(max_speed > 0.0)) throw TurnRequestError(concat({"max_speed = ", format_exact(max_speed), " m/s: must be positive"}));
  for (const auto& [lines, name] : {std::pair{lean_lines, "lean_lines"}, std::pair{steer_lines, "steer_lines"}}) {
    if (lines < 8 || lines > 10000) {
      throw TurnRequestError(concat({name, " = ", std::to_string(lines), ": must lie in [8, 10000]"}));
    }
  }
}

std::vector<TurnFamily> trace_turn_families(const WhippleModel& model, const FamilyOptions& options) {
  options.validate();
  const FamilyEquation F(model, options);
  SeedGrid grid(F, options);
  std::vector<TurnFamily> families;
  int curves = 0;
  const auto seed_from = [&](int i, int j, int i2, int j2) {
    if (!sign_change(grid.value(i, j), grid.value(i2, j2))) return;
    const PlanePoint p = grid.node(i, j), q0 = grid.node(i2, j2);
    const PlanePoint q{q0.phi, j2 < j ? q0.delta + 2.0 * kPi : q0.delta};
    const std::optional<PlanePoint> seed = zero_on_segment(F, p, q);
    // A seed within two steps of a traced curve lies on it (curves closer than that are
    // taken for one).
    if (!seed || grid.near_traced(*seed, 2.0 * options.step)) return;
    grid.visit(*seed, curves);
    add_families(F, trace_curve(F, grid, curves, *seed, options.step), families);
    ++curves;
  };
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.columns(); ++j) {
      seed_from(i, j, i, (j + 1) % grid.columns());
      if (i + 1 < grid.rows()) seed_from(i, j, i + 1, j);
    }
  }
  return families;
}

}  // namespace whipple
