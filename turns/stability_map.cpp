#include "whipple/turns/stability_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "boundary_tracing.hpp"
#include "upright_branch.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple {
namespace {

/// The largest step between two turns of a branch followed in lean from upright [rad]: the
/// guess of the next steer then lies within a few secant steps of it (upright_branch.hpp).
constexpr double kLeanSubstep = 0.01;

MapNode node_of(double v, double phi, const std::optional<BranchTurn>& b) {
  MapNode node{v, phi, std::nullopt, {}, std::nan(""), false};
  if (!b) return node;
  node.turn = b->turn;
  node.held = b->held;
  node.largest_real = b->held.eigenvalues[0].real();  // sorted by decreasing real part
  node.deciding_complex = b->held.eigenvalues[0].imag() != 0.0;
  return node;
}

/// The column of the grid at one speed: the branch followed from upright (delta = 0 at
/// phi = 0) up the leans in steps of at most kLeanSubstep, the steer extrapolated linearly.
std::vector<MapNode> column_at(const UprightBranch& branch, double v, const MapAxis& lean) {
  std::vector<MapNode> column;
  double phi_prev = 0.0, delta_prev = 0.0, slope = 0.0;
  bool lost = false;
  for (int j = 0; j < lean.count(); ++j) {
    const double phi = lean.value(j);
    std::optional<BranchTurn> b;
    if (!lost) {
      const int substeps = std::max(1, static_cast<int>(std::ceil((phi - phi_prev) / kLeanSubstep)));
      for (int k = 1; k <= substeps; ++k) {
        const double phi_k = phi_prev + (phi - phi_prev) * k / substeps;
        b = branch.at(v, phi_k, delta_prev + slope * (phi_k - phi_prev));
        if (!b) break;
        if (phi_k != phi_prev) slope = (b->turn.delta - delta_prev) / (phi_k - phi_prev);
        phi_prev = phi_k, delta_prev = b->turn.delta;
      }
      lost = !b;
    }
    column.push_back(node_of(v, phi, lost ? std::nullopt : b));
  }
  return column;
}

}  // namespace

int MapAxis::count() const { return static_cast<int>(std::floor((max - min) / step + 1e-6)) + 1; }

void StabilityMapOptions::validate() const {
  const auto check_axis = [](const MapAxis& axis, const char* name) {
    if (!std::isfinite(axis.min) || !std::isfinite(axis.max) || !(axis.step > 0.0) || !std::isfinite(axis.step))
      throw TurnRequestError(concat({name, ": the range must be finite with a positive step"}));
    if (!(axis.max > axis.min) || axis.count() < 2 || axis.count() > 1000)
      throw TurnRequestError(concat({name, ": the range must hold 2 to 1000 values (", format_exact(axis.min), ":",
                                     format_exact(axis.max), ":", format_exact(axis.step), ")"}));
  };
  check_axis(speed, "speed");
  check_axis(lean, "lean");
  if (!(speed.min > 0.6))
    throw TurnRequestError(
        concat({"speed: must be above 0.6 m/s, where the branch through upright turns its steer "
                "toward +-pi/2 (",
                format_exact(speed.min), ")"}));
  if (!(lean.min >= 0.0) || !(lean.max < std::numbers::pi / 2.0))
    throw TurnRequestError("lean: must lie in [0, pi/2) (the turns are mirror images to the other side)");
  if (!(boundary_step >= 0.01 && boundary_step <= 1.0))
    throw TurnRequestError(concat({"boundary_step: must lie in [0.01, 1] cells (", format_exact(boundary_step), ")"}));
}

StabilityMap stability_map(const WhippleModel& model, const StabilityMapOptions& options) {
  options.validate();
  StabilityMap map;
  map.options = options;
  const UprightBranch branch(model, options.held, options.method);
  for (int i = 0; i < options.speed.count(); ++i) {
    const std::vector<MapNode> column = column_at(branch, options.speed.value(i), options.lean);
    map.grid.insert(map.grid.end(), column.begin(), column.end());
  }
  const BoundaryTracer tracer(branch, map);
  map.boundaries = tracer.boundaries();
  map.meeting_points = tracer.meeting_points(map.boundaries);
  map.largest_stable_lean = tracer.largest_stable_lean(map.boundaries, map.meeting_points);
  return map;
}

}  // namespace whipple
