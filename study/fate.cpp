#include "whipple/study/fate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/simulation/initial_conditions.hpp"

namespace whipple::study {
namespace {

constexpr std::size_t kExtremaKept = 7;     // six half cycles, from three full cycles
constexpr std::size_t kLimitsCompared = 3;  // extrapolations of three half cycles in a row
const double kEFoldSquared = std::exp(2.0);
/// The linear rule must hold over a whole cycle of the slowest oscillation, and at least this
/// long [s]: the neglected terms change with the phase of the weave.
constexpr double kShortestWindow = 1.0;
/// Below this half amplitude a weave is left to the linear rule [rad]: the integration error
/// of the studies' tolerances is far smaller, the weaves worth a name far larger.
constexpr double kWeaveFloor = 1e-6;

Eigen::Vector4d lateral_state(const TrajectorySample& s) { return {s.q[kPhi], s.q[kDelta], s.u[kPhi], s.u[kDelta]}; }

/// The cubic that takes the values f0, f1 and slopes d0, d1 at the ends of [0, h], at s in [0, h].
double hermite(double f0, double d0, double f1, double d1, double h, double s) {
  const double x = s / h, x2 = x * x, x3 = x2 * x;
  return (2 * x3 - 3 * x2 + 1) * f0 + (x3 - 2 * x2 + x) * h * d0 + (-2 * x3 + 3 * x2) * f1 + (x3 - x2) * h * d1;
}

/// The lean at the zero of phi_dot between samples a and b, whose phi_dot differ in sign
/// (or b's is zero): the zero of phi_dot's cubic (slopes phi_ddot), by bisection, then phi's
/// cubic (slopes phi_dot) there. Third-order accurate in the output step; at the extremum of
/// phi an error in its time enters phi only to second order.
double lean_at_rate_zero(const TrajectorySample& a, const TrajectorySample& b) {
  const double h = b.t - a.t;
  const auto rate = [&](double s) { return hermite(a.u[kPhi], a.phi_ddot, b.u[kPhi], b.phi_ddot, h, s); };
  double low = 0.0, high = h;
  const bool falling = a.u[kPhi] > 0.0;
  for (int i = 0; i < 60 && high - low > 1e-15 * h; ++i) {
    const double middle = 0.5 * (low + high);
    ((rate(middle) > 0.0) == falling ? low : high) = middle;
  }
  return hermite(a.q[kPhi], a.u[kPhi], b.q[kPhi], b.u[kPhi], h, 0.5 * (low + high));
}

}  // namespace

FateWatch::FateWatch(const BicycleParameters& p, FateRules rules) : rules_(rules), linear_(linear_model(p)), g_(p.g) {
  const WhippleModel model(p);
  const ConsistentState upright = consistent_state(model, InitialConditions{.v = 1.0});
  const Energy<double> e = energy(model, upright.q, upright.u);
  upright_potential_ = e.potential;
  upright_kinetic_at_1_ = e.kinetic;
}

double FateWatch::upright_speed(double total, double v) const {
  const double v2 = (total - upright_potential_) / upright_kinetic_at_1_;
  return std::copysign(std::sqrt(std::max(v2, 0.0)), v);
}

void FateWatch::decompose(double v) {
  v_ref_ = v;
  modes_ = eigen_decomposition_4x4(state_matrix(linear_, v, g_));
  window_ = kShortestWindow;
  if (modes_)
    for (const std::complex<double>& lambda : modes_->lambda)
      if (lambda.imag() != 0.0) window_ = std::max(window_, 2.0 * std::numbers::pi / std::abs(lambda.imag()));
}

LinearLook FateWatch::look(const TrajectorySample& s) {
  if (!modes_) decompose(s.v);
  LinearLook look;
  if (!modes_) return look;  // defective at this speed (the double root of v_d): no look
  const EigenDecomposition4x4& m = *modes_;
  const Eigen::Vector4d x = lateral_state(s);
  const Eigen::Matrix4d A_ref = state_matrix(linear_, v_ref_, g_);
  const Eigen::Matrix4d A = state_matrix(linear_, s.v, g_);
  const Eigen::Matrix4d A_E = state_matrix(linear_, upright_speed(s.total, s.v), g_);
  Eigen::Vector4d r = Eigen::Vector4d(s.u[kPhi], s.u[kDelta], s.phi_ddot, s.delta_ddot) - A * x;  // (5.3)
  r.head<2>().setZero();  // the first two rows of A x are the rates themselves
  const Eigen::Vector4cd z = m.V_inverse * x.cast<std::complex<double>>();
  const Eigen::Vector4cd e = m.V_inverse * r.cast<std::complex<double>>();
  const double D = (m.V_inverse * (A - A_ref).cast<std::complex<double>>() * m.V).norm();
  const double D_E = (m.V_inverse * (A_E - A_ref).cast<std::complex<double>>() * m.V).norm();
  look.z_norm = z.norm();
  look.remainder_rate = look.z_norm > 0.0 ? e.norm() / look.z_norm : 0.0;
  look.neglected_rate = std::max(D, D_E) + look.remainder_rate;
  look.max_real = m.lambda.real().maxCoeff();
  double unstable2 = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double re = m.lambda[k].real();
    if (re <= 0.0) continue;
    unstable2 += std::norm(z[k]);
    look.min_unstable_real = look.min_unstable_real == 0.0 ? re : std::min(look.min_unstable_real, re);
    if (m.lambda[k].imag() == 0.0) look.real_unstable = true;
  }
  look.z_unstable_norm = std::sqrt(unstable2);
  return look;
}

std::optional<Fate> FateWatch::linear_fate(const TrajectorySample& s) {
  // The verdict at a look with the neglected terms' rate eta.
  const auto verdict = [&](const LinearLook& l, double eta) -> std::optional<Fate> {
    if (l.max_real == 0.0) return std::nullopt;  // neutral (or no look): the linear model cannot say
    const bool stable = l.max_real < 0.0;
    if (l.z_norm == 0.0) return stable ? Fate::recovered : (l.real_unstable ? Fate::capsizes : Fate::weave_grows);
    // d|z|/dt <= (max Re lambda + eta) |z|: as |z| decays, so does eta. But
    // d|z_u|/dt >= min_u Re lambda |z_u| - eta |z|, and as |z| grows so does eta, as |z|^2
    // (the lateral equations are odd in the lateral state: the bicycle's mirror symmetry), so
    // the margin is asked of eta at the amplitude of an e-fold growth: e^2 eta.
    const bool decided =
        stable ? rules_.safety * eta <= -l.max_real
               : rules_.safety * kEFoldSquared * eta * l.z_norm <= l.min_unstable_real * l.z_unstable_norm;
    if (!decided) return std::nullopt;
    if (stable) return Fate::recovered;
    return l.real_unstable ? Fate::capsizes : Fate::weave_grows;
  };
  const LinearLook l = look(s);
  if (std::optional<Fate> fate = verdict(l, l.neglected_rate)) return fate;
  // The decomposition is of an earlier speed. Where the verdict would hold without the
  // perturbation D that this brings, decompose at the sample's own speed and look again.
  if (v_ref_ == s.v || !verdict(l, l.remainder_rate)) return std::nullopt;
  decompose(s.v);
  const LinearLook anew = look(s);
  return verdict(anew, anew.neglected_rate);
}

bool FateWatch::weave_settled() {
  if (extrema_.size() < 6) return false;
  const std::size_t k = extrema_.size() - 1;
  const auto half = [&](std::size_t j) { return 0.5 * std::abs(extrema_[j] - extrema_[j - 1]); };
  const auto mean = [&](std::size_t j) { return 0.5 * (extrema_[j] + extrema_[j - 1]); };
  const double h = half(k);
  // Like with like: a half cycle against the one a full cycle before it.
  const double dh1 = h - half(k - 2), dh0 = half(k - 2) - half(k - 4);
  const double dm1 = mean(k) - mean(k - 2), dm0 = mean(k - 2) - mean(k - 4);
  // Aitken's extrapolation of the half amplitudes, exact for a geometric approach to a
  // limit: a weave that dies out converges to 0, one that settles on a periodic orbit to
  // its half amplitude there.
  const double curvature = dh1 - dh0;
  const double limit = curvature != 0.0 ? h - dh1 * dh1 / curvature : h;
  weave_limits_.push_back(limit);
  if (weave_limits_.size() > kLimitsCompared) weave_limits_.pop_front();
  if (h < kWeaveFloor || weave_limits_.size() < kLimitsCompared) return false;
  const auto [lowest, highest] = std::minmax_element(weave_limits_.begin(), weave_limits_.end());
  // Converging (neither half amplitude nor mean moving more than a cycle before), to a limit
  // that is no dying out, and which the last extrapolations, over more than a cycle, agree on.
  return std::abs(dh1) <= std::abs(dh0) && std::abs(dm1) <= std::abs(dm0) && limit >= 0.5 * h &&
         *highest - *lowest <= rules_.weave_tolerance * h;
}

bool FateWatch::turn_steady(const TrajectorySample& s) {
  const double rate = std::max(std::abs(s.u[kPhi]), std::abs(s.u[kDelta]));
  if (rate >= rules_.steady_rate) {
    slow_rates_.clear();
    return false;
  }
  if (slow_rates_.empty()) slow_since_ = s.t;
  slow_rates_.emplace_back(s.t, rate);
  const double hold = rules_.steady_hold;
  if (s.t - slow_since_ < hold) return false;
  while (slow_rates_.front().first < s.t - hold) slow_rates_.pop_front();
  // A lean that the rates could have made within the hold is no turn: near upright, the
  // linear rule decides.
  if (std::abs(s.q[kPhi]) < 10.0 * rules_.steady_rate * hold) return false;
  double first = 0.0, second = 0.0;  // the largest rate in each half of the hold
  for (const auto& [t, r] : slow_rates_) {
    double& largest = t < s.t - 0.5 * hold ? first : second;
    largest = std::max(largest, r);
  }
  return second < first;
}

bool FateWatch::observe(const TrajectorySample& s) {
  if (fate_) return true;
  bool new_extremum = false;
  if (previous_) {
    const double a = previous_->u[kPhi], b = s.u[kPhi];
    if ((a > 0.0 && b <= 0.0) || (a < 0.0 && b >= 0.0)) {
      extrema_.push_back(lean_at_rate_zero(*previous_, s));
      if (extrema_.size() > kExtremaKept) extrema_.pop_front();
      new_extremum = true;
    }
  }
  previous_ = s;
  // The linear rule's verdict must hold at every sample for a window (at rest, at once).
  const std::optional<Fate> verdict = linear_fate(s);
  if (!verdict) {
    verdict_.reset();
  } else if (verdict != verdict_) {
    verdict_ = verdict;
    verdict_since_ = s.t;
  }
  const bool at_rest = (lateral_state(s).array() == 0.0).all();
  if (verdict_ && (at_rest || s.t - verdict_since_ >= window_)) fate_ = verdict_;
  if (!fate_) {
    if (new_extremum && weave_settled())
      fate_ = Fate::bounded_weave;
    else if (turn_steady(s))
      fate_ = Fate::steady_turn;
  }
  if (fate_) {
    decided_at_ = s.t;
    final_speed_ = *fate_ == Fate::recovered ? upright_speed(s.total, s.v) : s.v;
  }
  return fate_.has_value();
}

}  // namespace whipple::study
