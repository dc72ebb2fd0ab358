// The turns of the branch through upright straight running at a speed (stability_map.hpp):
// the steer at (v, phi) as a zero of cross(c, a s + b) (turn_equations.hpp) next to a guess
// from a nearby point of the branch, and each turn's eigenvalues with the held quantity.
#pragma once

#include <optional>

#include "whipple/turns/stability_map.hpp"
#include "whipple/turns/turn_equations.hpp"

namespace whipple {

/// A turn of the branch and its eigenvalues with the held quantity.
struct BranchTurn {
  SteadyTurn turn;  ///< by steady_turn_state: its torque-held `stability` is not computed
  HeldEigenvalues held;
};

/// p1 .. p4 of the monic characteristic polynomial of A (Faddeev-LeVerrier).
std::array<double, 4> quartic_of(const Eigen::Matrix4d& A);

/// The torque-held A (TurnStability) deflated by its null vector n (the family's tangent, the
/// smallest singular value's right vector): in an orthogonal basis Q whose first column is n,
/// Q^T A Q has a first column of zeros, so its lower 4 x 4 block has the other four
/// eigenvalues. Where one of them crosses 0 the 5 x 5 A has a double 0, whose eigenvalues a
/// solver finds only to the square root of the rounding; the block's is simple.
Eigen::Matrix4d deflated(const Eigen::Matrix<double, 5, 5>& A);

/// The Hurwitz determinant p1 p2 p3 - p3^2 - p1^2 p4 of the monic quartic (as
/// linear/characteristic_polynomial.hpp's of (6.5)): zero where a pair of roots is +-i omega.
double hurwitz_determinant(const std::array<double, 4>& p);

class UprightBranch {
 public:
  UprightBranch(const WhippleModel& model, HeldQuantity held, DifferentiationMethod method);

  /// The turn of the branch at speed v and lean phi whose steer is the zero of the turn's
  /// scalar next to delta_guess: by the secant method from it, or where that does not
  /// converge within 0.05 rad, the zero nearest it (bracketed by steps growing from 1e-4 rad
  /// to 0.2 rad, then Brent's method); nullopt where none is within 0.2 rad or no
  /// configuration exists.
  std::optional<BranchTurn> at(double v, double phi, double delta_guess) const;

  /// The eigenvalues of `turn` with the held quantity.
  HeldEigenvalues held_eigenvalues(const SteadyTurn& turn) const;

  const WhippleModel& model() const { return equations_.model(); }

 private:
  TurnEquations equations_;
  HeldQuantity held_;
  DifferentiationMethod method_;
};

}  // namespace whipple
