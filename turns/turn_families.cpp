#include "whipple/turns/turn_families.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sign_change.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/linear/brent.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/turns/turn_equations.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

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
  const double d = std::remainder(delta, 2.0 * std::numbers::pi);  // in [-pi, pi]
  return d == -std::numbers::pi ? std::numbers::pi : d;
}

/// The scalar whose zero curves are the families, and the turn at a point of them.
class FamilyEquation {
 public:
  FamilyEquation(const WhippleModel& model, const FamilyOptions& options)
      : equations_(model), path_(equations_), options_(options) {}

  double operator()(PlanePoint p) const {
    if (!(std::abs(p.phi) < std::numbers::pi / 2.0)) return kNaN;
    try {
      const TurnCoefficients c = path_.at(p.phi, p.delta, options_.speed.has_value());
      return options_.speed ? speed_turn_residual(c, rear_rate_squared()) : torque_turn_residual(c, p.delta, 0.0);
    } catch (const NoConfigurationError&) {
      return kNaN;
    }
  }

  const TurnEquations& equations() const { return equations_; }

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
/// and from delta = 0 and pi (where the hands-free function is 0 / 0), periodic in delta;
/// which of its edges the traced curves cross (a seed on a crossed edge lies on a traced
/// curve: the sign change is that curve's), and the traced segments by cell.
class SeedGrid {
 public:
  /// An edge between two neighbouring nodes: along a row (to column j + 1) or a column.
  enum class Edge { along_row, along_column };

  SeedGrid(const FamilyEquation& F, const FamilyOptions& options)
      : rows_(options.lean_lines),
        columns_(options.steer_lines),
        dphi_(std::numbers::pi / rows_),
        ddelta_(2.0 * std::numbers::pi / columns_),
        values_(rows_ * columns_),
        crossed_(2 * rows_ * columns_),
        segments_(rows_ * columns_) {
    for (int i = 0; i < rows_; ++i) {
      for (int j = 0; j < columns_; ++j) values_[i * columns_ + j] = F(node(i, j));
    }
  }

  int rows() const { return rows_; }
  int columns() const { return columns_; }
  PlanePoint node(int i, int j) const {
    return {-std::numbers::pi / 2.0 + (i + 0.5) * dphi_, -std::numbers::pi + (j + 0.5) * ddelta_};
  }
  double value(int i, int j) const { return values_[i * columns_ + column(j)]; }

  bool crossed(Edge edge, int i, int j) const { return crossed_[edge_index(edge, i, j)]; }
  void mark(Edge edge, int i, int j) { crossed_[edge_index(edge, i, j)] = true; }

  /// Records the segment p -> q of curve `curve`: the edges it crosses, and the segment in
  /// the cells of its ends (a segment is shorter than a cell).
  void record(PlanePoint p, PlanePoint q, int curve) {
    for (int i = 0; i < rows_; ++i) {  // crossings of the rows of nodes
      const double phi_i = node(i, 0).phi;
      if ((p.phi < phi_i) == (q.phi < phi_i)) continue;
      const double delta = p.delta + (phi_i - p.phi) / (q.phi - p.phi) * (q.delta - p.delta);
      mark(Edge::along_row, i, static_cast<int>(std::floor((wrapped_steer(delta) + std::numbers::pi) / ddelta_ - 0.5)));
    }
    const double lo = std::min(p.delta, q.delta), hi = std::max(p.delta, q.delta);
    for (double k = std::ceil((lo + std::numbers::pi) / ddelta_ - 0.5); - std::numbers::pi + (k + 0.5) * ddelta_ < hi;
         ++k) {
      const double delta_k = -std::numbers::pi + (k + 0.5) * ddelta_;  // a column of nodes, unwrapped
      const double phi = p.phi + (delta_k - p.delta) / (q.delta - p.delta) * (q.phi - p.phi);
      const int i = static_cast<int>(std::floor((phi + std::numbers::pi / 2.0) / dphi_ - 0.5));
      if (i >= 0 && i + 1 < rows_) mark(Edge::along_column, i, static_cast<int>(k));
    }
    for (const PlanePoint end : {p, q}) {
      if (const std::optional<int> k = cell(end)) segments_[*k].push_back({p, q, curve});
    }
  }

  /// Whether a segment of a curve other than `curve` passes within r of p, parallel to t
  /// (|cos| > 0.9): p is on that curve again, not crossing it.
  bool on_other_curve(PlanePoint p, PlanePoint t, double r, int curve) const {
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const std::optional<int> k = cell({p.phi + di * dphi_, p.delta + dj * ddelta_});
        if (!k) continue;
        for (const Segment& s : segments_[*k]) {
          if (s.curve != curve && s.passes_near(p, t, r)) return true;
        }
      }
    }
    return false;
  }

 private:
  struct Segment {
    PlanePoint p, q;
    int curve;

    bool passes_near(PlanePoint x, PlanePoint t, double r) const {
      const double shift = std::round((x.delta - p.delta) / (2.0 * std::numbers::pi)) * 2.0 *
                           std::numbers::pi;  // the same turn of delta
      const double dx = x.phi - p.phi, dy = x.delta - shift - p.delta;
      const double ex = q.phi - p.phi, ey = q.delta - p.delta, length2 = ex * ex + ey * ey;
      const double along = std::clamp((dx * ex + dy * ey) / length2, 0.0, 1.0);
      const double parallel = std::abs(t.phi * ex + t.delta * ey) / std::sqrt(length2);
      return std::hypot(dx - along * ex, dy - along * ey) < r && parallel > 0.9;
    }
  };

  int column(int j) const { return ((j % columns_) + columns_) % columns_; }
  std::size_t edge_index(Edge edge, int i, int j) const {
    return (edge == Edge::along_row ? 0 : rows_ * columns_) + i * columns_ + column(j);
  }
  std::optional<int> cell(PlanePoint p) const {
    const int i = static_cast<int>(std::floor((p.phi + std::numbers::pi / 2.0) / dphi_));
    const int j = static_cast<int>(std::floor((wrapped_steer(p.delta) + std::numbers::pi) / ddelta_));
    if (i < 0 || i >= rows_) return std::nullopt;
    return i * columns_ + column(j);
  }

  int rows_, columns_;
  double dphi_, ddelta_;
  std::vector<double> values_;
  std::vector<bool> crossed_;                   ///< edges along rows, then along columns
  std::vector<std::vector<Segment>> segments_;  ///< by cell
};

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
/// back to the seed. It stops where it runs onto a curve traced before.
std::vector<PlanePoint> trace_one_way(const FamilyEquation& F, SeedGrid& grid, int curve, PlanePoint seed, PlanePoint t,
                                      double step, bool& closed) {
  constexpr int kMaxPoints = 200000;  // a curve of the range's perimeter many times over
  constexpr int kHalvings = 4;        // the step shrinks to 1/16 where the curve bends sharply
  // The corrector puts points on the curve to rounding, but a chord strays from the curve by
  // kappa h^2 / 8, and the curvature kappa reaches about 40 1/rad (at the bends near steer
  // +-2.98 rad of the benchmark's hands-free families); 0.05 h beyond that.
  const double same_curve = 0.05 * step + 5.0 * step * step;
  std::vector<PlanePoint> points;
  PlanePoint p = seed;
  double arc = 0.0;
  while (static_cast<int>(points.size()) < kMaxPoints) {
    std::optional<PlanePoint> q;
    for (int halving = 0; halving <= kHalvings && !q; ++halving) {
      q = next_point(F, p, t, std::ldexp(step, -halving));
      // A turn of more than 60 degrees in one step is the corrector changing to another curve.
      if (q && ((q->phi - p.phi) * t.phi + (q->delta - p.delta) * t.delta) < 0.5 * distance(*q, p)) q.reset();
    }
    if (!q) break;
    const double length = distance(*q, p);
    t = {(q->phi - p.phi) / length, (q->delta - p.delta) / length};  // secant predictor
    if (grid.on_other_curve(*q, t, same_curve, curve)) break;
    grid.record(p, *q, curve);
    p = *q;
    arc += length;
    if (arc > 2.0 * step &&
        std::hypot(p.phi - seed.phi, std::remainder(p.delta - seed.delta, 2.0 * std::numbers::pi)) < step) {
      closed = true;
      break;
    }
    points.push_back(p);
  }
  return points;
}

/// The whole curve through a seed, in order.
std::vector<PlanePoint> trace_curve(const FamilyEquation& F, SeedGrid& grid, int curve, PlanePoint seed, double step) {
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

/// The pieces of a curve that are turns in range (and satisfy the equations of motion: the
/// pitch of a point, solved afresh, is on the branch the curve was traced on).
void add_families(const FamilyEquation& F, const std::vector<PlanePoint>& curve, std::vector<TurnFamily>& families) {
  TurnFamily family;
  for (const PlanePoint& p : curve) {
    std::optional<SteadyTurn> turn;
    try {
      turn = F.turn_at(p);
    } catch (const NoConfigurationError&) {
    }
    if (turn && turn_holds(*turn, F.equations())) {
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
  if (speed && !std::isfinite(*speed))
    throw TurnRequestError(concat({"speed v is not finite: ", format_exact(*speed)}));
  // Below 1e-3 rad the families hold hundreds of thousands of points, each linearized; above
  // 0.04 rad the distance that tells a curve met again (trace_one_way) reaches a quarter step.
  if (!(step >= 1e-3 && step <= 0.04)) {
    throw TurnRequestError(concat({"step = ", format_exact(step), " rad: must lie in [0.001, 0.04]"}));
  }
  if (!(max_speed > 0.0))
    throw TurnRequestError(concat({"max_speed = ", format_exact(max_speed), " m/s: must be positive"}));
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
  const auto seed_from = [&](SeedGrid::Edge edge, int i, int j) {
    const int i2 = edge == SeedGrid::Edge::along_row ? i : i + 1, j2 = edge == SeedGrid::Edge::along_row ? j + 1 : j;
    if (grid.crossed(edge, i, j) || !sign_change(grid.value(i, j), grid.value(i2, j2))) return;
    const PlanePoint p = grid.node(i, j), q = grid.node(i2, j2);  // j + 1 = columns: delta beyond pi
    const std::optional<PlanePoint> seed = zero_on_segment(F, p, q);
    if (!seed) return;
    grid.mark(edge, i, j);
    add_families(F, trace_curve(F, grid, curves, *seed, options.step), families);
    ++curves;
  };
  for (int i = 0; i < grid.rows(); ++i) {
    for (int j = 0; j < grid.columns(); ++j) {
      seed_from(SeedGrid::Edge::along_row, i, j);
      if (i + 1 < grid.rows()) seed_from(SeedGrid::Edge::along_column, i, j);
    }
  }
  return families;
}

}  // namespace whipple
