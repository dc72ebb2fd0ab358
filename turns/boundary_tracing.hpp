// The boundaries of a stability map (stability_map.hpp) traced by continuation in the plane of
// the grid's indices (x, y) = ((v - v_min) / v_step, (phi - phi_min) / phi_step), so that a
// step is a fraction of a cell on both axes: from a seed, a predictor along the tangent and
// the secant method on the line normal to it give the next point, each a zero of the
// crossing's function to rounding, whose gradient (by central differences) gives the next
// tangent; the curve ends on the map's edges (its last point solved on the edge) or where it
// closes on itself.
#pragma once

#include <optional>
#include <vector>

#include "upright_branch.hpp"
#include "whipple/turns/stability_map.hpp"

namespace whipple {

class BoundaryTracer {
 public:
  /// `map`'s grid filled (stability_map.cpp); both must outlive the tracer.
  BoundaryTracer(const UprightBranch& branch, const StabilityMap& map);

  /// Every boundary that the sign changes on the grid's edges seed.
  std::vector<Boundary> boundaries() const;
  /// Where two of them meet, by Newton's method on the two conditions.
  std::vector<MeetingPoint> meeting_points(const std::vector<Boundary>& boundaries) const;
  /// The highest point of the stable region (stability_map.hpp).
  std::optional<BoundaryPoint> largest_stable_lean(const std::vector<Boundary>& boundaries,
                                                   const std::vector<MeetingPoint>& meetings) const;

 private:
  struct Plane {
    double x, y;
  };
  struct Solved {
    Plane p;
    BranchTurn b;
    Plane gradient;
  };
  using Conditions = std::array<double, 2> (*)(const HeldEigenvalues&);

  std::optional<BranchTurn> turn_at(Plane p, double delta_guess) const;
  /// The gradient of the crossing's function at p by central differences.
  Plane gradient(BoundaryKind kind, Plane p, double delta_guess) const;
  /// The crossing's zero on the line n.p = c (n a unit vector) next to `start`, with the
  /// gradient there.
  std::optional<Solved> on_line(BoundaryKind kind, Plane start, Plane n, double c, double delta_guess) const;
  std::optional<Solved> where_both(Conditions g, Plane start, double delta_guess) const;
  std::vector<Solved> trace(BoundaryKind kind, const Solved& seed, double direction, bool& closed) const;
  bool inside(Plane p) const;
  BoundaryPoint point_of(const BranchTurn& b, BoundaryKind kind) const;
  Plane plane_of(const BoundaryPoint& p) const;
  std::optional<BoundaryPoint> highest_point(const Boundary& boundary, std::size_t k) const;

  const UprightBranch& branch_;
  const StabilityMap& map_;
  int nx_, ny_;
};

}  // namespace whipple
