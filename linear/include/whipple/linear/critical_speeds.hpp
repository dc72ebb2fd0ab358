// The critical speeds of the linearized model (section 6(b), Table 2(a)): v_d where two
// real roots merge into the weave pair, v_w where the weave stabilizes (Hopf), v_c where
// the capsize root crosses 0 (pitchfork), and the self-stable range (v_w, v_c).
#pragma once

#include <optional>
#include <utility>

#include "whipple/linear/linear_model.hpp"

namespace whipple {

/// The critical speeds of one bicycle; std::nullopt where the bicycle has no such speed in
/// the searched range (CriticalSpeedSearch).
struct CriticalSpeeds {
  std::optional<double> v_d;       ///< lowest speed where two real roots merge into the weave [m/s]
  std::optional<double> v_w;       ///< lowest speed where the weave turns stable (Hopf) [m/s]
  std::optional<double> v_c;       ///< lowest speed where the capsize root crosses 0 [m/s]
  std::optional<double> lambda_d;  ///< the double real root at v_d (Table 2(a) lambda_d) [1/s]
  std::optional<double> omega_w;   ///< Im of the weave root at v_w, lambda_w = +-i omega_w [1/s]

  /// The self-stable range (v_w, v_c), when both exist and v_w < v_c.
  std::optional<std::pair<double, double>> self_stable_range() const;
};

/// Where the critical speeds are searched: 0 <= v <= v_max, bracketed on a grid of `step`.
/// Two events closer together than `step` can be missed.
struct CriticalSpeedSearch {
  double v_max{100.0};  ///< upper end of the searched speeds [m/s]
  double step{0.01};    ///< grid spacing for bracketing [m/s]
};

/// The critical speeds for speeds 0 <= v <= search.v_max (by symmetry, those of v < 0 are
/// their negatives). Each is bracketed on the grid and then converged to machine precision:
/// - v_c closed form: the constant coefficient of (6.5), det(g K0 + v^2 K2), is a quadratic
///   in v^2; the root where the capsize root passes 0, then one Newton step on it;
/// - v_w: Brent's method on the Hurwitz determinant a1 a2 a3 - a0 a3^2 - a1^2 a4 of (6.5)
///   (divided by v^2, which it contains), zero where a root pair is +-i omega, at a bracket
///   where the weave's real part turns from positive to negative;
/// - v_d: Brent's method on the discriminant of the quartic (6.5), at a bracket where the
///   weave appears, then Newton's method on det P(s, v) = dP/ds (s, v) = 0 for the double
///   root (s, v) = (lambda_d, v_d).
CriticalSpeeds critical_speeds(const LinearModel& model, double g, const CriticalSpeedSearch& search = {});

}  // namespace whipple
