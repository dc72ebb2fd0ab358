// The stability map of the turns that continue upright (stability_map.hpp): its boundaries
// end on lean 0 at Table 2's v_w and v_c, are zeros of an eigenvalue's real part, separate
// stable from unstable grid points, and bound the largest stable lean; the same with the
// torque and with the speed held. On a bicycle with two oscillatory modes, the hopf-hopf
// meeting point.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <vector>

#include "nonlinear_bicycles.hpp"
#include "reference_data.hpp"
#include "whipple/turns/stability_map.hpp"

namespace whipple {
namespace {

class StabilityMapTest : public ::testing::TestWithParam<HeldQuantity> {
 protected:
  /// One map for each held quantity, shared by the tests.
  static const StabilityMap& map(HeldQuantity held) {
    static const StabilityMap torque = make(HeldQuantity::steer_torque), speed = make(HeldQuantity::speed);
    return held == HeldQuantity::speed ? speed : torque;
  }
  static StabilityMap make(HeldQuantity held) {
    StabilityMapOptions options;
    options.held = held;
    options.speed = {2.0, 8.0, 0.5};
    options.lean = {0.0, 0.6, 0.05};
    return stability_map(test::benchmark_model(), options);
  }
};

/// The smallest |Re lambda| of a point's eigenvalues over their scale.
double closest_to_axis(const HeldEigenvalues& h) {
  double closest = INFINITY;
  for (const std::complex<double>& lambda : h.eigenvalues) closest = std::min(closest, std::abs(lambda.real()));
  return closest / h.scale();
}

/// The distance [cells] from (v, phi) to the nearest polyline of a boundary of `kind`.
double cells_from_boundary(const StabilityMap& m, BoundaryKind kind, double v, double phi) {
  double nearest = INFINITY;
  for (const Boundary& b : m.boundaries) {
    if (b.kind != kind) continue;
    for (std::size_t k = 1; k < b.points.size(); ++k) {
      const BoundaryPoint &c = b.points[k - 1], &d = b.points[k];
      const double ex = d.v - c.v, ey = d.phi - c.phi;
      const double t = std::clamp(((v - c.v) * ex + (phi - c.phi) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      nearest = std::min(
          nearest, std::hypot((v - c.v - t * ex) / m.options.speed.step, (phi - c.phi - t * ey) / m.options.lean.step));
    }
  }
  return nearest;
}

TEST_P(StabilityMapTest, BoundariesEndOnUprightAtTable2sWeaveAndCapsizeSpeeds) {
  const validation::PaperCharacteristicValues table = test::reference_characteristic_values("benchmark_table2a.json");
  const StabilityMap& m = map(GetParam());
  bool hopf = false, real = false;
  for (const Boundary& b : m.boundaries) {
    for (const BoundaryPoint* end : {&b.points.front(), &b.points.back()}) {
      if (end->phi != 0.0) continue;
      // 1e-6 m/s: the bar; the upright linearization of the nonlinear model equals
      // the linear one to rounding and v_w, v_c are printed to 10 digits.
      if (b.kind == BoundaryKind::hopf) {
        hopf = true;
        EXPECT_NEAR(end->v, table.v_w, 1e-6);
      } else {
        real = true;
        EXPECT_NEAR(end->v, table.v_c, 1e-6);
      }
    }
  }
  EXPECT_TRUE(hopf);
  EXPECT_TRUE(real);
}

TEST_P(StabilityMapTest, EveryBoundaryPointHasAnEigenvalueOnTheImaginaryAxis) {
  int points = 0;
  for (const Boundary& b : map(GetParam()).boundaries) {
    for (const BoundaryPoint& p : b.points) {
      // 1e-9 of the eigenvalues' scale: each point a zero of p4 or of the Hurwitz determinant
      // to rounding, far below this bound (a 5 x 5 A's double zero eigenvalue, undeflated, gave
      // 5e-9: upright_branch.hpp)
      EXPECT_LT(closest_to_axis(p.held), 1e-9) << "v " << p.v << " phi " << p.phi;
      if (b.kind == BoundaryKind::hopf) {
        EXPECT_GT(p.omega, 0.0);
      }
      ++points;
    }
  }
  EXPECT_GT(points, 20);
}

TEST_P(StabilityMapTest, GridPointsOnEitherSideOfABoundaryHaveOppositeStability) {
  const StabilityMap& m = map(GetParam());
  const int nx = m.options.speed.count(), ny = m.options.lean.count();
  // Crossings of the grid edge a -> b (in speed and lean) by the boundaries' segments.
  const auto crossings = [&](double va, double pa, double vb, double pb) {
    int n = 0;
    const auto side = [](double ox, double oy, double ex, double ey, double qx, double qy) {
      return (ex - ox) * (qy - oy) - (ey - oy) * (qx - ox);
    };
    for (const Boundary& b : m.boundaries) {
      for (std::size_t k = 1; k < b.points.size(); ++k) {
        const BoundaryPoint &c = b.points[k - 1], &d = b.points[k];
        if (side(va, pa, vb, pb, c.v, c.phi) * side(va, pa, vb, pb, d.v, d.phi) <= 0.0 &&
            side(c.v, c.phi, d.v, d.phi, va, pa) * side(c.v, c.phi, d.v, d.phi, vb, pb) <= 0.0)
          ++n;
      }
    }
    return n;
  };
  int checked = 0;
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < ny; ++j) {
      for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{0, 1}}) {
        if (i + di >= nx || j + dj >= ny) continue;
        const MapNode &a = m.grid[i * ny + j], &b = m.grid[(i + di) * ny + j + dj];
        if (!a.turn || !b.turn) continue;
        const int n = crossings(a.v, a.phi, b.v, b.phi);
        // an eigenvalue changes the sign of its real part only on a boundary
        if (a.held.stable != b.held.stable) {
          EXPECT_GT(n, 0) << "v " << a.v << " phi " << a.phi;
        }
        // one crossing of a stable point's edge: the other side unstable
        if (n == 1 && (a.held.stable || b.held.stable)) {
          EXPECT_NE(a.held.stable, b.held.stable) << "v " << a.v << " phi " << a.phi;
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 4);
}

TEST_P(StabilityMapTest, TheLargestStableLeanLiesOnABoundary) {
  const StabilityMap& m = map(GetParam());
  ASSERT_TRUE(m.largest_stable_lean);
  const BoundaryPoint& top = *m.largest_stable_lean;
  // as the boundary points (above)
  EXPECT_LT(closest_to_axis(top.held), 1e-9);
  for (const MapNode& node : m.grid) {
    if (node.turn && node.held.stable) {
      EXPECT_LE(node.phi, top.phi) << "v " << node.v;
    }
  }
  // on a traced boundary: within a chord's sag (1e-3 rad at 0.25 cells) of its polyline
  EXPECT_LT(std::min(cells_from_boundary(m, BoundaryKind::hopf, top.v, top.phi),
                     cells_from_boundary(m, BoundaryKind::real, top.v, top.phi)),
            0.02);  // cells
}

// The weave's Hopf boundary ends on the capsize boundary where its pair's imaginary part
// falls to 0: a double zero eigenvalue, listed as a meeting point of its own kind.
TEST_P(StabilityMapTest, TheWeavesHopfBoundaryEndsAtADoubleZero) {
  const StabilityMap& m = map(GetParam());
  std::vector<const BoundaryPoint*> double_zeros;
  for (const MeetingPoint& meeting : m.meeting_points)
    if (meeting.kind == "double-zero") double_zeros.push_back(&meeting.point);
  // the map's one place where a pair's imaginary part reaches 0 on a Hopf boundary
  ASSERT_EQ(double_zeros.size(), 1u);
  const BoundaryPoint& p = *double_zeros.front();
  const HeldEigenvalues& h = p.held;
  const double scale = h.scale();
  // p3 = p4 = 0 relative to their size, scale^3 and scale^4: Newton's zero (converged to
  // 1e-11 cells) of both, evaluated by Faddeev-LeVerrier to rounding (1e-14 or so), far below
  // 1e-9, the boundary points' bound.
  EXPECT_LT(std::abs(h.p[2]) / std::pow(scale, 3), 1e-9);
  EXPECT_LT(std::abs(h.p[3]) / std::pow(scale, 4), 1e-9);
  // so two eigenvalues are 0, each found only to the square root of the rounding (a double
  // root): 1e-6 of the scale bounds them, as it does a pair's real part on a Hopf boundary
  // (boundary_tracing.cpp)
  std::array<double, 4> moduli{};
  for (std::size_t k = 0; k < 4; ++k) moduli[k] = std::abs(h.eigenvalues[k]);
  std::sort(moduli.begin(), moduli.end());
  EXPECT_LT(moduli[1] / scale, 1e-6);
  EXPECT_GT(moduli[2] / scale, 1e-3);  // and only two
  // On the capsize boundary: within a chord's sag of its polyline (as the largest stable lean).
  EXPECT_LT(cells_from_boundary(m, BoundaryKind::real, p.v, p.phi), 0.02);  // cells
  // At a Hopf boundary's end: the Hurwitz curve's first point past the double zero has two
  // real roots summing to 0 and ends the boundary, so its last point lies within a step of it.
  double nearest_end = INFINITY;
  for (const Boundary& b : m.boundaries) {
    if (b.kind != BoundaryKind::hopf) continue;
    for (const BoundaryPoint* end : {&b.points.front(), &b.points.back()})
      nearest_end = std::min(
          nearest_end, std::hypot((end->v - p.v) / m.options.speed.step, (end->phi - p.phi) / m.options.lean.step));
  }
  EXPECT_LE(nearest_end, m.options.boundary_step);  // cells
}

// The settings of ours: the grid's steps (which seed the boundaries) and the boundary's step
// (between its points). Halving all three moves no result: the largest stable lean and the
// meeting points are Newton's zeros, the boundaries' ends on lean 0 likewise.
TEST_P(StabilityMapTest, ResultsDoNotMoveWhenTheStepsAreHalved) {
  const StabilityMap& coarse = map(GetParam());
  StabilityMapOptions options = coarse.options;
  options.speed.step /= 2.0;
  options.lean.step /= 2.0;
  options.boundary_step /= 2.0;
  const StabilityMap fine = stability_map(test::benchmark_model(), options);
  ASSERT_EQ(fine.boundaries.size(), coarse.boundaries.size());
  ASSERT_EQ(fine.meeting_points.size(), coarse.meeting_points.size());
  ASSERT_TRUE(fine.largest_stable_lean && coarse.largest_stable_lean);
  // Each a zero of conditions converged to 1e-11 cells (boundary_tracing.cpp) and a
  // golden-section maximum to 1e-9 cells: 1e-8 rad and m/s, 1e-6 m/s for the maximum's speed
  // (a maximum fixes its abscissa only to the square root of the rounding of its lean).
  EXPECT_NEAR(fine.largest_stable_lean->phi, coarse.largest_stable_lean->phi, 1e-8);
  EXPECT_NEAR(fine.largest_stable_lean->v, coarse.largest_stable_lean->v, 1e-6);
  for (std::size_t k = 0; k < fine.meeting_points.size(); ++k) {
    EXPECT_EQ(fine.meeting_points[k].kind, coarse.meeting_points[k].kind);
    EXPECT_NEAR(fine.meeting_points[k].point.v, coarse.meeting_points[k].point.v, 1e-8);
    EXPECT_NEAR(fine.meeting_points[k].point.phi, coarse.meeting_points[k].point.phi, 1e-8);
  }
}

// A benchmark bicycle changed so that two oscillatory modes cross the imaginary axis together
// (tests/data/hopf_hopf_bicycle.txt): its map has a hopf-hopf meeting point, which the
// benchmark bicycle's maps have not (docs/turns.md). A small grid around it, for both held
// quantities (at 3.376 m/s, 0.0764 rad with the torque held, 3.604 m/s, 0.1254 rad with the
// speed held).
class HopfHopfStabilityMapTest : public ::testing::TestWithParam<HeldQuantity> {
 protected:
  static const WhippleModel& model() {
    static const WhippleModel two_pairs_model(
        load_bicycle((std::filesystem::path(WHIPPLE_TEST_DATA_DIR) / "hopf_hopf_bicycle.txt").string()).values);
    return two_pairs_model;
  }
  static StabilityMapOptions grid(HeldQuantity held) {
    StabilityMapOptions options;
    options.held = held;
    options.speed = {3.0, 4.0, 0.25};
    options.lean = {0.0, 0.15, 0.05};
    return options;
  }
  /// The map's hopf-hopf meeting point (none: nullptr), and that it is the only one.
  static const MeetingPoint* hopf_hopf(const StabilityMap& m) {
    const MeetingPoint* found = nullptr;
    for (const MeetingPoint& meeting : m.meeting_points) {
      if (meeting.kind != "hopf-hopf") continue;
      EXPECT_EQ(found, nullptr) << "a second hopf-hopf meeting point";
      found = &meeting;
    }
    return found;
  }
};

TEST_P(HopfHopfStabilityMapTest, BothComplexPairsLieOnTheImaginaryAxis) {
  const StabilityMap m = stability_map(model(), grid(GetParam()));
  const MeetingPoint* meeting = hopf_hopf(m);
  ASSERT_NE(meeting, nullptr);
  const HeldEigenvalues& h = meeting->point.held;
  const double scale = h.scale();
  for (const std::complex<double>& lambda : h.eigenvalues) {
    // Two complex pairs, none near a real root: every imaginary part is a sizeable part of
    // the scale (the two pairs' frequencies are 0.93 and 3.81 1/s with the torque held, 0.67 and
    // 4.20 1/s with the speed held).
    EXPECT_GT(std::abs(lambda.imag()) / scale, 0.1);
    // Newton's zero of both pairs' real parts (converged to 1e-11 cells, boundary_tracing.cpp),
    // simple eigenvalues evaluated to rounding (1e-14 of the scale or so): far below 1e-9, the
    // bound of every boundary point.
    EXPECT_LT(std::abs(lambda.real()) / scale, 1e-9);
  }
}

// As for the benchmark bicycle's meeting points: halving the grid's steps and the boundary's
// step moves the hopf-hopf point, a Newton's zero converged to 1e-11 cells, by less than 1e-8
// rad and m/s.
TEST_P(HopfHopfStabilityMapTest, ThePointDoesNotMoveWhenTheStepsAreHalved) {
  StabilityMapOptions options = grid(GetParam());
  const StabilityMap coarse = stability_map(model(), options);
  options.speed.step /= 2.0;
  options.lean.step /= 2.0;
  options.boundary_step /= 2.0;
  const StabilityMap fine = stability_map(model(), options);
  const MeetingPoint *a = hopf_hopf(coarse), *b = hopf_hopf(fine);
  ASSERT_TRUE(a != nullptr && b != nullptr);
  EXPECT_NEAR(b->point.v, a->point.v, 1e-8);
  EXPECT_NEAR(b->point.phi, a->point.phi, 1e-8);
}

INSTANTIATE_TEST_SUITE_P(Held, HopfHopfStabilityMapTest,
                         ::testing::Values(HeldQuantity::steer_torque, HeldQuantity::speed),
                         [](const auto& info) { return info.param == HeldQuantity::speed ? "speed" : "torque"; });

INSTANTIATE_TEST_SUITE_P(Held, StabilityMapTest, ::testing::Values(HeldQuantity::steer_torque, HeldQuantity::speed),
                         [](const auto& info) { return info.param == HeldQuantity::speed ? "speed" : "torque"; });

}  // namespace
}  // namespace whipple
