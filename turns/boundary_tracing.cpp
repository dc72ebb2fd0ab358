#include "boundary_tracing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "secant_root.hpp"
#include "sign_change.hpp"

namespace whipple {
namespace {

/// A complex pair's eigenvalue nearest the imaginary axis (positive imaginary part), or
/// nullopt when all four are real.
std::optional<std::complex<double>> pair_nearest_axis(const HeldEigenvalues& h) {
  std::optional<std::complex<double>> best;
  for (const std::complex<double>& lambda : h.eigenvalues) {
    if (lambda.imag() > 0.0 && (!best || std::abs(lambda.real()) < std::abs(best->real()))) best = lambda;
  }
  return best;
}

/// The function whose zeros are the boundary of `kind` (stability_map.hpp).
double crossing(BoundaryKind kind, const HeldEigenvalues& h) {
  return kind == BoundaryKind::hopf ? hurwitz_determinant(h.p) : h.p[3];
}

/// A Hurwitz zero is a Hopf point when a complex pair lies on the imaginary axis there (else
/// two real roots of opposite signs, or two pairs mirrored in the axis): to 1e-6 of the
/// eigenvalues' scale, far above the rounding of a traced point and far below a pair's real
/// part elsewhere.
constexpr double kOnAxis = 1e-6;
bool is_hopf_point(const HeldEigenvalues& h) {
  const std::optional<std::complex<double>> pair = pair_nearest_axis(h);
  return pair && std::abs(pair->real()) <= kOnAxis * h.scale() && pair->imag() > kOnAxis * h.scale();
}

std::array<double, 2> hopf_and_real(const HeldEigenvalues& h) { return {hurwitz_determinant(h.p), h.p[3]}; }

/// A double zero eigenvalue (a Bogdanov-Takens point): with p4 = 0 the quartic is lambda
/// (lambda^3 + p1 lambda^2 + p2 lambda + p3), so p3 = 0 as well puts a second root at 0. The
/// Hurwitz determinant, p3 (p1 p2 - p3) there, vanishes with it: a Hopf boundary ends there on
/// a real one, its pair's imaginary part falling to 0, and the Hurwitz curve goes on as two
/// real roots of opposite signs. p3 and p4 cross 0 transversally there, a regular pair for
/// Newton's method.
std::array<double, 2> double_zero(const HeldEigenvalues& h) { return {h.p[2], h.p[3]}; }

/// The real parts of two complex pairs, ordered by their imaginary parts (NaN with fewer pairs).
std::array<double, 2> two_pairs(const HeldEigenvalues& h) {
  std::vector<std::complex<double>> pairs;
  for (const std::complex<double>& lambda : h.eigenvalues)
    if (lambda.imag() > 0.0) pairs.push_back(lambda);
  if (pairs.size() != 2) return {std::nan(""), std::nan("")};
  if (pairs[0].imag() < pairs[1].imag()) std::swap(pairs[0], pairs[1]);
  return {pairs[0].real(), pairs[1].real()};
}

/// The step of the central differences of the gradient and of the secant method's first
/// secant, in cells: the functions are smooth on the scale of a cell and evaluated to
/// rounding, so the gradient has about 8 digits, plenty for a tangent, and the first secant's
/// slope is the derivative's to 1e-6, plenty for a first step (the residual is evaluated
/// exactly).
constexpr double kGradientStep = 1e-6;
/// Newton's method and the secant method have converged when a step is below this, in cells.
constexpr double kConverged = 1e-11;

}  // namespace

BoundaryTracer::BoundaryTracer(const UprightBranch& branch, const StabilityMap& map)
    : branch_(branch), map_(map), nx_(map.options.speed.count()), ny_(map.options.lean.count()) {}

std::optional<BranchTurn> BoundaryTracer::turn_at(Plane p, double delta_guess) const {
  return branch_.at(map_.options.speed.value(p.x), map_.options.lean.value(p.y), delta_guess);
}

bool BoundaryTracer::inside(Plane p) const { return p.x >= 0.0 && p.x <= nx_ - 1.0 && p.y >= 0.0 && p.y <= ny_ - 1.0; }

BoundaryTracer::Plane BoundaryTracer::gradient(BoundaryKind kind, Plane p, double delta_guess) const {
  const auto F = [&](Plane q) {
    const std::optional<BranchTurn> b = turn_at(q, delta_guess);
    return b ? crossing(kind, b->held) : std::nan("");
  };
  const double h = kGradientStep;
  return {(F({p.x + h, p.y}) - F({p.x - h, p.y})) / (2.0 * h), (F({p.x, p.y + h}) - F({p.x, p.y - h})) / (2.0 * h)};
}

std::optional<BoundaryTracer::Solved> BoundaryTracer::on_line(BoundaryKind kind, Plane start, Plane n, double c,
                                                              double delta_guess) const {
  // The points of the line n.p = c (n a unit vector) are p0 + sigma d, with p0 the start's
  // projection and d along the line: the crossing's zero in sigma by the secant method, its
  // first secant over kGradientStep (Newton's step to 1e-6 of the slope).
  const Plane d{-n.y, n.x};
  const double r = c - (n.x * start.x + n.y * start.y);
  const Plane p0{start.x + r * n.x, start.y + r * n.y};
  const auto point = [&](double sigma) { return Plane{p0.x + sigma * d.x, p0.y + sigma * d.y}; };
  double delta = delta_guess;
  std::optional<BranchTurn> last;  // at the sigma last evaluated
  const auto F = [&](double sigma) {
    last = turn_at(point(sigma), delta);
    if (!last) return std::nan("");
    delta = last->turn.delta;
    return crossing(kind, last->held);
  };
  const double f0 = F(0.0);
  if (std::isnan(f0)) return std::nullopt;
  const std::optional<double> sigma = detail::secant_root(
      F, 0.0, f0, {.first_step = kGradientStep}, [](double step, double) { return std::abs(step) < kConverged; });
  if (!sigma) return std::nullopt;
  const Plane p = point(*sigma);
  return Solved{p, *last, gradient(kind, p, last->turn.delta)};
}

std::optional<BoundaryTracer::Solved> BoundaryTracer::where_both(Conditions conditions, Plane start,
                                                                 double delta_guess) const {
  Plane p = start;
  double delta = delta_guess;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const std::optional<BranchTurn> b = turn_at(p, delta);
    if (!b) return std::nullopt;
    delta = b->turn.delta;
    const auto G = [&](Plane q) {
      const std::optional<BranchTurn> bq = turn_at(q, delta);
      return bq ? conditions(bq->held) : std::array<double, 2>{std::nan(""), std::nan("")};
    };
    const double h = kGradientStep;
    const std::array<double, 2> g = conditions(b->held), xp = G({p.x + h, p.y}), xm = G({p.x - h, p.y}),
                                yp = G({p.x, p.y + h}), ym = G({p.x, p.y - h});
    const double a11 = (xp[0] - xm[0]) / (2 * h), a12 = (yp[0] - ym[0]) / (2 * h);
    const double a21 = (xp[1] - xm[1]) / (2 * h), a22 = (yp[1] - ym[1]) / (2 * h);
    const double det = a11 * a22 - a12 * a21;
    if (!std::isfinite(det) || det == 0.0) return std::nullopt;
    const Plane dp{(-g[0] * a22 + g[1] * a12) / det, (-a11 * g[1] + a21 * g[0]) / det};
    p = {p.x + dp.x, p.y + dp.y};
    if (std::hypot(dp.x, dp.y) > 2.0) return std::nullopt;  // left the neighbourhood of the seed
    if (std::hypot(dp.x, dp.y) < kConverged) {
      const std::optional<BranchTurn> last = turn_at(p, delta);
      if (!last) return std::nullopt;
      return Solved{p, *last, {}};
    }
  }
  return std::nullopt;
}

std::vector<BoundaryTracer::Solved> BoundaryTracer::trace(BoundaryKind kind, const Solved& seed, double direction,
                                                          bool& closed) const {
  const double step = map_.options.boundary_step;
  std::vector<Solved> points;
  Solved at = seed;
  Plane t{-seed.gradient.y * direction, seed.gradient.x * direction};
  double h = step;
  constexpr int kMaxPoints = 100000;
  while (static_cast<int>(points.size()) < kMaxPoints) {
    const double norm = std::hypot(t.x, t.y);
    if (!(norm > 0.0)) break;
    t = {t.x / norm, t.y / norm};
    const Plane q{at.p.x + h * t.x, at.p.y + h * t.y};
    std::optional<Solved> next = on_line(kind, q, t, t.x * q.x + t.y * q.y, at.b.turn.delta);
    if (!next || std::hypot(next->p.x - q.x, next->p.y - q.y) > h) {
      h /= 2.0;  // the corrector left the step's neighbourhood: a shorter step
      if (h < step / 64.0) break;
      continue;
    }
    if (!inside(next->p)) {
      // The last point on the edge the step crossed: the one of the smallest fraction.
      double fraction = 2.0;
      Plane n{}, start{};
      double c = 0.0;
      const auto edge = [&](double from, double to, double bound, Plane normal) {
        if ((to - bound) * (from - bound) >= 0.0) return;
        const double f = (bound - from) / (to - from);
        if (f < fraction) {
          fraction = f, n = normal, c = bound;
          start = {at.p.x + f * (next->p.x - at.p.x), at.p.y + f * (next->p.y - at.p.y)};
        }
      };
      edge(at.p.x, next->p.x, 0.0, {1, 0});
      edge(at.p.x, next->p.x, nx_ - 1.0, {1, 0});
      edge(at.p.y, next->p.y, 0.0, {0, 1});
      edge(at.p.y, next->p.y, ny_ - 1.0, {0, 1});
      if (fraction <= 1.0) {
        if (std::optional<Solved> last = on_line(kind, start, n, c, at.b.turn.delta)) points.push_back(*last);
      }
      break;
    }
    const Plane previous_t = t;
    at = *next;
    points.push_back(at);
    t = {-at.gradient.y, at.gradient.x};
    if (t.x * previous_t.x + t.y * previous_t.y < 0.0) t = {-t.x, -t.y};
    h = std::min(step, 2.0 * h);
    if (points.size() > 3 && std::hypot(at.p.x - seed.p.x, at.p.y - seed.p.y) < step) {
      closed = true;
      break;
    }
  }
  return points;
}

BoundaryPoint BoundaryTracer::point_of(const BranchTurn& b, BoundaryKind kind) const {
  BoundaryPoint p{b.turn.v, b.turn.phi, b.turn.delta, b.turn.T_delta, b.turn.radius, 0.0, b.held};
  if (kind == BoundaryKind::hopf) {
    if (const std::optional<std::complex<double>> pair = pair_nearest_axis(b.held)) p.omega = pair->imag();
  }
  return p;
}

BoundaryTracer::Plane BoundaryTracer::plane_of(const BoundaryPoint& p) const {
  return {(p.v - map_.options.speed.min) / map_.options.speed.step,
          (p.phi - map_.options.lean.min) / map_.options.lean.step};
}

std::vector<Boundary> BoundaryTracer::boundaries() const {
  std::vector<Boundary> all;
  for (const BoundaryKind kind : {BoundaryKind::hopf, BoundaryKind::real}) {
    std::vector<std::vector<Plane>> traced;  // every curve of this kind, for the seeds it covers
    const auto covered = [&](Plane a, Plane b) {
      for (const std::vector<Plane>& curve : traced) {
        for (std::size_t k = 1; k < curve.size(); ++k) {
          const Plane c = curve[k - 1], d = curve[k];
          const auto side = [](Plane o, Plane e, Plane q) {
            return (e.x - o.x) * (q.y - o.y) - (e.y - o.y) * (q.x - o.x);
          };
          if (side(a, b, c) * side(a, b, d) <= 0.0 && side(c, d, a) * side(c, d, b) <= 0.0) return true;
        }
      }
      return false;
    };
    // A seed within a fraction of a step of a traced curve lies on it (its chords can miss an
    // edge that the curve crosses near a node).
    const auto near_traced = [&](Plane p) {
      for (const std::vector<Plane>& curve : traced) {
        for (std::size_t k = 1; k < curve.size(); ++k) {
          const Plane c = curve[k - 1], d = curve[k];
          const double ex = d.x - c.x, ey = d.y - c.y, length2 = ex * ex + ey * ey;
          const double t = length2 > 0.0 ? std::clamp(((p.x - c.x) * ex + (p.y - c.y) * ey) / length2, 0.0, 1.0) : 0.0;
          if (std::hypot(p.x - c.x - t * ex, p.y - c.y - t * ey) < 0.1 * map_.options.boundary_step) return true;
        }
      }
      return false;
    };
    const auto value = [&](int i, int j) {
      const MapNode& node = map_.grid[i * ny_ + j];
      return node.turn ? crossing(kind, node.held) : std::nan("");
    };
    for (int i = 0; i < nx_; ++i) {
      for (int j = 0; j < ny_; ++j) {
        for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
          if (i + di >= nx_ || j + dj >= ny_) continue;
          const double f0 = value(i, j), f1 = value(i + di, j + dj);
          if (!sign_change(f0, f1)) continue;
          const Plane a{double(i), double(j)}, b{double(i + di), double(j + dj)};
          if (covered(a, b)) continue;
          const double t = f0 / (f0 - f1);
          const Plane start{a.x + t * di, a.y + t * dj};
          const Plane n = di ? Plane{0, 1} : Plane{1, 0};
          const std::optional<Solved> seed =
              on_line(kind, start, n, di ? double(j) : double(i), map_.grid[i * ny_ + j].turn->delta);
          if (!seed || near_traced(seed->p)) continue;
          bool closed = false;
          std::vector<Solved> back = trace(kind, *seed, -1.0, closed);
          std::vector<Solved> curve(back.rbegin(), back.rend());
          curve.push_back(*seed);
          if (!closed) {
            const std::vector<Solved> ahead = trace(kind, *seed, 1.0, closed);
            curve.insert(curve.end(), ahead.begin(), ahead.end());
          }
          std::vector<Plane> plane;
          for (const Solved& s : curve) plane.push_back(s.p);
          if (closed) plane.push_back(plane.front());
          traced.push_back(plane);
          // A Hurwitz curve is a Hopf boundary where a pair is on the axis: split elsewhere.
          Boundary boundary{kind, {}};
          for (const Solved& s : curve) {
            if (kind == BoundaryKind::hopf && !is_hopf_point(s.b.held)) {
              if (boundary.points.size() > 1) all.push_back(boundary);
              boundary.points.clear();
              continue;
            }
            boundary.points.push_back(point_of(s.b, kind));
          }
          if (boundary.points.size() > 1) all.push_back(boundary);
        }
      }
    }
  }
  return all;
}

std::vector<MeetingPoint> BoundaryTracer::meeting_points(const std::vector<Boundary>& boundaries) const {
  std::vector<MeetingPoint> found;
  const auto add = [&](const char* kind, Conditions conditions, const BoundaryPoint& a, const BoundaryPoint& b,
                       double fa, double fb) {
    const double t = fa / (fa - fb);
    const Plane pa = plane_of(a), pb = plane_of(b);
    const std::optional<Solved> s =
        where_both(conditions, {pa.x + t * (pb.x - pa.x), pa.y + t * (pb.y - pa.y)}, a.delta);
    if (!s || !inside(s->p)) return;
    for (const MeetingPoint& m : found) {
      const Plane q = plane_of(m.point);
      if (std::hypot(q.x - s->p.x, q.y - s->p.y) < 1e-6) return;  // met from the other boundary
    }
    found.push_back({kind, point_of(s->b, conditions == double_zero ? BoundaryKind::real : BoundaryKind::hopf)});
  };
  for (const Boundary& boundary : boundaries) {
    for (std::size_t k = 1; k < boundary.points.size(); ++k) {
      const BoundaryPoint &a = boundary.points[k - 1], &b = boundary.points[k];
      if (boundary.kind == BoundaryKind::hopf) {
        if (sign_change(a.held.p[3], b.held.p[3])) add("hopf-real", hopf_and_real, a, b, a.held.p[3], b.held.p[3]);
        // on a Hopf boundary the other pair's real part is -p1 / 2
        const double ra = two_pairs(a.held)[0] + two_pairs(a.held)[1], rb = two_pairs(b.held)[0] + two_pairs(b.held)[1];
        if (sign_change(ra, rb)) add("hopf-hopf", two_pairs, a, b, ra, rb);
      } else {
        const double ha = hurwitz_determinant(a.held.p), hb = hurwitz_determinant(b.held.p);
        if (sign_change(ha, hb) && is_hopf_point(b.held)) add("hopf-real", hopf_and_real, a, b, ha, hb);
        // on a real boundary p4 = 0: a sign change of p3 is a second root crossing 0
        if (sign_change(a.held.p[2], b.held.p[2])) add("double-zero", double_zero, a, b, a.held.p[2], b.held.p[2]);
      }
    }
  }
  return found;
}

namespace {

/// Every eigenvalue but those on the imaginary axis (to kOnAxis of the scale) decays: the
/// point bounds the stable region.
bool bounds_stable_region(const HeldEigenvalues& h) {
  int on_axis = 0;
  for (const std::complex<double>& lambda : h.eigenvalues) {
    if (std::abs(lambda.real()) <= kOnAxis * h.scale()) {
      ++on_axis;
    } else if (lambda.real() > 0.0) {
      return false;
    }
  }
  return on_axis > 0;
}

}  // namespace

std::optional<BoundaryPoint> BoundaryTracer::highest_point(const Boundary& boundary, std::size_t k) const {
  // The lean on the boundary at speed index x: Newton's method on the line x = const.
  const Plane p0 = plane_of(boundary.points[k - 1]), p2 = plane_of(boundary.points[k + 1]);
  const double delta = boundary.points[k].delta;
  const auto at = [&](double x) -> std::optional<Solved> {
    const double f = (x - p0.x) / (p2.x - p0.x);
    return on_line(boundary.kind, {x, p0.y + f * (p2.y - p0.y)}, {1, 0}, x, delta);
  };
  // Golden-section search for the largest lean on [x0, x2], to 1e-9 cells.
  constexpr double r = 0.6180339887498949;
  double a = std::min(p0.x, p2.x), b = std::max(p0.x, p2.x);
  if (b - a < 1e-12) return std::nullopt;
  double c = b - r * (b - a), d = a + r * (b - a);
  std::optional<Solved> fc = at(c), fd = at(d);
  while (b - a > 1e-9) {
    if (!fc || !fd) return std::nullopt;
    if (fc->p.y > fd->p.y) {
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = at(c);
    } else {
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = at(d);
    }
  }
  if (!fc) return std::nullopt;
  return point_of(fc->b, boundary.kind);
}

std::optional<BoundaryPoint> BoundaryTracer::largest_stable_lean(const std::vector<Boundary>& boundaries,
                                                                 const std::vector<MeetingPoint>& meetings) const {
  // The stable grid points connected (through neighbours on the grid) to stable straight
  // running, the map's lowest lean: the region a rider reaches from upright.
  std::vector<char> reached(map_.grid.size(), 0);
  std::vector<int> stack;
  for (int i = 0; i < nx_; ++i) {
    const MapNode& node = map_.grid[i * ny_];
    if (node.turn && node.held.stable) reached[i * ny_] = 1, stack.push_back(i * ny_);
  }
  double top = -std::numeric_limits<double>::infinity(), v_low = top, v_high = top;
  bool first = true;
  while (!stack.empty()) {
    const int k = stack.back();
    stack.pop_back();
    const MapNode& node = map_.grid[k];
    if (first || node.phi > top) top = node.phi;
    v_low = first ? node.v : std::min(v_low, node.v), v_high = first ? node.v : std::max(v_high, node.v);
    first = false;
    const int i = k / ny_, j = k % ny_;
    for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int a = i + di, b = j + dj;
      if (a < 0 || a >= nx_ || b < 0 || b >= ny_ || reached[a * ny_ + b]) continue;
      const MapNode& next = map_.grid[a * ny_ + b];
      if (next.turn && next.held.stable) reached[a * ny_ + b] = 1, stack.push_back(a * ny_ + b);
    }
  }
  if (first || top >= map_.options.lean.value(ny_ - 1.0)) return std::nullopt;  // none, or it reaches the top
  // The region's top lies within a cell above its highest grid point and within a cell of its
  // speeds: on a boundary's highest point or a meeting point that bounds a stable region.
  const MapAxis& lean = map_.options.lean;
  const MapAxis& speed = map_.options.speed;
  std::optional<BoundaryPoint> best;
  const auto consider = [&](const std::optional<BoundaryPoint>& p) {
    if (!p || !bounds_stable_region(p->held)) return;
    if (p->phi < top || p->phi > top + lean.step || p->v < v_low - speed.step || p->v > v_high + speed.step) return;
    if (!best || p->phi > best->phi) best = p;
  };
  for (const Boundary& boundary : boundaries) {
    for (std::size_t k = 1; k + 1 < boundary.points.size(); ++k) {
      const double y = boundary.points[k].phi;
      if (y >= boundary.points[k - 1].phi && y >= boundary.points[k + 1].phi) consider(highest_point(boundary, k));
    }
  }
  for (const MeetingPoint& m : meetings) consider(m.point);
  return best;
}

}  // namespace whipple
