// A run's fate, decided as it goes (docs/studies.md, "Outcomes"): the watch reads each
// sample and says when the run's future is certain, so that the run can stop there.
// - Near upright straight running the linear model (5.3) at the sample's speed decides, once
//   the terms it neglects are small beside its slowest rate: recovered (every mode decays),
//   capsizes (a real root is unstable) or weave_grows (only the weave pair is).
// - Away from it: a weave whose half amplitude and mean have converged (a periodic orbit
//   that attracts: bounded_weave), or lean and steer rates that stay tiny and keep falling
//   (steady_turn).
#pragma once

#include <deque>
#include <optional>

#include "whipple/core/parameters.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/simulation/trajectory.hpp"

namespace whipple::study {

/// What the watch decides.
enum class Fate {
  recovered,      ///< near upright, every mode of the linear model decays
  capsizes,       ///< near upright, a real root of the linear model is unstable
  weave_grows,    ///< near upright, the weave pair alone is unstable
  bounded_weave,  ///< a weave that has settled on a periodic orbit
  steady_turn,    ///< lean and steer rates that stay tiny and keep falling
};

/// The constants of the rules; docs/studies.md ("Outcomes") says how each was measured.
struct FateRules {
  /// beta: near upright, the linear model's slowest rate must exceed the rate of the terms
  /// it neglects this many times over.
  double safety = 10.0;
  /// A weave has settled when the extrapolations of its half amplitude from three half
  /// cycles in a row agree to this fraction of it.
  double weave_tolerance = 1e-2;
  /// |phi_dot| and |delta_dot| of a steady turn stay below this [rad/s] ...
  double steady_rate = 1e-4;
  /// ... for this long, the second half's largest below the first half's [s].
  double steady_hold = 2.0;
};

/// The linear model's look at one state: x = (phi, delta, phi_dot, delta_dot) in the modal
/// coordinates z = V^-1 x of A(v_ref) = V Lambda V^-1, which A(v) = A(v_ref) + (A(v) - A(v_ref))
/// and the neglected terms r = (0, 0, phi_ddot, delta_ddot) - A(v) x perturb:
/// dz/dt = Lambda z + D z + V^-1 r with D = V^-1 (A(v) - A(v_ref)) V.
struct LinearLook {
  double max_real{};           ///< largest Re lambda of A(v_ref) [1/s]
  double min_unstable_real{};  ///< smallest positive Re lambda [1/s]; 0 where none is positive
  bool real_unstable{};        ///< a real root with Re lambda > 0 (the capsize)
  double z_norm{};             ///< |z|
  double z_unstable_norm{};    ///< |z| over the unstable modes
  /// eta = ||D||_F (the larger of the sample's speed and the energy's upright speed) +
  /// |V^-1 r| / |z|: what the neglected terms add to every modal rate [1/s].
  double neglected_rate{};
  double remainder_rate{};  ///< |V^-1 r| / |z| alone [1/s]
};

class FateWatch {
 public:
  /// For runs of the bicycle `p`: its linear model (5.3) and the energy of its upright
  /// straight running. @throws as WhippleModel and linear_model for a bicycle they refuse.
  explicit FateWatch(const BicycleParameters& p, FateRules rules = {});

  /// Reads the next sample, in time order; true once the fate is decided (it then stays).
  bool observe(const TrajectorySample& s);

  const std::optional<Fate>& fate() const { return fate_; }
  /// The time of the sample that decided it [s].
  double decided_at() const { return decided_at_; }
  /// recovered: the speed of upright straight running with the run's energy, where the
  /// lateral motion dies out [m/s].
  double final_speed() const { return final_speed_; }
  /// bounded_weave: the half amplitude of phi that the weave settles on [rad].
  double weave_half_amplitude() const { return weave_limits_.empty() ? 0.0 : weave_limits_.back(); }

  /// The speed of upright straight running at total energy `total`, of the sign of `v` (the
  /// kinetic energy of that motion is quadratic in the speed) [m/s].
  double upright_speed(double total, double v) const;

  /// The linear model's look at the sample, in the modes of the speed last decomposed at.
  LinearLook look(const TrajectorySample& s);

 private:
  std::optional<Fate> linear_fate(const TrajectorySample& s);
  bool weave_settled();
  bool turn_steady(const TrajectorySample& s);
  void decompose(double v);

  FateRules rules_;
  LinearModel linear_;
  double g_{};
  double upright_potential_{}, upright_kinetic_at_1_{};  ///< P0 and T1: E(v) = P0 + T1 v^2 [J, J s^2/m^2]
  double v_ref_{};
  std::optional<EigenDecomposition4x4> modes_;
  double window_{};              ///< how long the linear rule's verdict must hold [s]
  std::optional<Fate> verdict_;  ///< the linear rule's verdict at every sample since verdict_since_
  double verdict_since_{};
  std::optional<TrajectorySample> previous_;
  std::deque<double> extrema_;       ///< of phi, the last seven [rad]
  std::deque<double> weave_limits_;  ///< the last extrapolated half amplitudes [rad]
  /// (t, max(|phi_dot|, |delta_dot|)) over the last steady_hold while below steady_rate,
  /// since slow_since_.
  std::deque<std::pair<double, double>> slow_rates_;
  double slow_since_{};
  std::optional<Fate> fate_;
  double decided_at_{};
  double final_speed_{};
};

}  // namespace whipple::study
