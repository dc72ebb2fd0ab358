// Where the steady turns that continue upright straight running are stable, over speed v
// and lean phi: at each (v, phi) the turn of the branch through lean 0, steer 0 at that speed
// (a zero of cross(c, a s + b), turn_equations.hpp, followed in lean from straight running),
// linearized with the steer torque or the speed held (speed_held_stability.hpp). Its four
// eigenvalues are the roots of a monic quartic lambda^4 + p1 lambda^3 + p2 lambda^2 + p3 lambda
// + p4 (with the torque held, the linearization's characteristic polynomial divided by the
// family's lambda), so the boundaries are zero curves of smooth functions of (v, phi), as in
// linear/critical_speeds.hpp: a real eigenvalue crosses 0 where p4 = 0 ("real"), a complex
// pair crosses the imaginary axis where the Hurwitz determinant p1 p2 p3 - p3^2 - p1^2 p4 = 0
// with a pair +-i omega among the roots ("hopf"). They are seeded by the sign changes of
// these functions on the grid's edges and traced by continuation (a predictor along the
// tangent and Newton's method on the line normal to it), each to the map's edges.
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "whipple/nonlinear/linearization.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/steady_turn.hpp"

namespace whipple {

/// Evenly spaced values min, min + step, ..., max.
struct MapAxis {
  double min{}, max{}, step{};
  int count() const;  ///< the number of values, max included to a millionth of a step
  double value(double index) const { return min + index * step; }
};

struct StabilityMapOptions {
  HeldQuantity held = HeldQuantity::steer_torque;
  MapAxis speed{1.0, 10.0, 0.25};  ///< forward speed v [m/s]
  MapAxis lean{0.0, 0.6, 0.02};    ///< lean phi [rad]
  /// Between the points of a traced boundary, in units of the grid's cells.
  double boundary_step = 0.25;
  DifferentiationMethod method = DifferentiationMethod::automatic;

  /// @throws TurnRequestError (turn_search.hpp) naming the field: a speed not above 0.6 m/s
  ///   (near 0.58 m/s the benchmark branch through upright turns its steer to +-pi/2), a lean
  ///   below 0 or not below pi/2, a step not positive, fewer than 2 or more than 1000 values
  ///   on an axis, a boundary step not in [0.01, 1].
  void validate() const;
};

/// The four eigenvalues of a turn with the held quantity, and the quartic they are roots of.
struct HeldEigenvalues {
  std::array<std::complex<double>, 4> eigenvalues;  ///< by decreasing real part
  std::array<double, 4> p{};                        ///< p1 .. p4 of the quartic
  double T_thetaR{};                                ///< with the speed held: its drive torque [N m]
  bool stable{};
  double scale() const;  ///< the largest |lambda| [1/s]
};

/// A grid point: the turn there on the branch through upright, if the branch reaches it.
struct MapNode {
  double v{}, phi{};
  std::optional<SteadyTurn> turn;  ///< its `stability` left empty (steady_turn_state): `held` judges it
  HeldEigenvalues held;
  double largest_real{};    ///< the largest real part of the four [1/s]
  bool deciding_complex{};  ///< the eigenvalue of that real part is one of a complex pair
};

enum class BoundaryKind { hopf, real };

/// A point of a boundary, with the turn there.
struct BoundaryPoint {
  double v{}, phi{}, delta{}, T_delta{}, radius{};
  double omega{};  ///< hopf: the crossing pair's imaginary part [1/s]; real: 0
  HeldEigenvalues held;
};

struct Boundary {
  BoundaryKind kind{};
  std::vector<BoundaryPoint> points;
};

/// Where two boundaries meet: a real and a complex crossing together ("hopf-real"), two
/// complex pairs on the imaginary axis together ("hopf-hopf"), or a double zero eigenvalue
/// ("double-zero": p3 = p4 = 0, where a Hopf boundary ends on a real one, its pair's
/// imaginary part falling to 0), by Newton's method on the two conditions.
struct MeetingPoint {
  std::string kind;
  BoundaryPoint point;
};

struct StabilityMap {
  StabilityMapOptions options;
  std::vector<MapNode> grid;  ///< speed-major: grid[i * leans + j] at speed i, lean j
  std::vector<Boundary> boundaries;
  std::vector<MeetingPoint> meeting_points;
  /// The largest lean of the stable region that stable straight running (the map's lowest
  /// lean) belongs to, connected through the grid's stable points: on its boundary (a
  /// boundary's highest point or a meeting point); empty when no turn at the lowest lean is
  /// stable or the region reaches the map's largest lean. (Other stable regions, thinner than
  /// a cell, may lie between boundaries elsewhere: the figure shows the boundaries.)
  std::optional<BoundaryPoint> largest_stable_lean;
};

/// The map over options.speed x options.lean.
/// @throws TurnRequestError as options.validate().
StabilityMap stability_map(const WhippleModel& model, const StabilityMapOptions& options);

}  // namespace whipple
