#include "whipple/integrators/erk_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "dop853_tableau.hpp"
#include "whipple/common/check.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {

namespace {

constexpr double kRoundoff = std::numeric_limits<double>::epsilon();
// Hairer's DOP853 defaults: a new step is 0.9 of the size the error estimate asks for, and
// between 1/3 and 6 times the last one.
constexpr double kSafety = 0.9;
constexpr double kMaxShrink = 3.0;
constexpr double kMaxGrowth = 6.0;
constexpr int kOrder = 8;

/// Whether a and b are nonzero with opposite signs.
bool changes_sign(double a, double b) { return a != 0.0 && b != 0.0 && (a < 0.0) != (b < 0.0); }
/// A root function's component that changes sign from a to b (or reaches zero from a nonzero a).
bool crosses(double a, double b) { return changes_sign(a, b) || (a != 0.0 && b == 0.0); }

}  // namespace

ErkIntegrator::ErkIntegrator(RhsFunction rhs, double t0, const std::vector<double>& y0, const ErkSettings& settings)
    : rhs_(std::move(rhs)),
      n_(y0.size()),
      rtol_(settings.rtol),
      atol_(settings.atol),
      t_(t0),
      y_(y0),
      f_(n_),
      y_old_(n_),
      y_end_(n_),
      k_(dop853::kExtendedStages * n_),
      work_(n_),
      dense_(7 * n_) {
  WHIPPLE_THROW_UNLESS(settings.atol.size() == y0.size(),
                       "ErkIntegrator: y0 (" + std::to_string(y0.size()) + " entries) and atol (" +
                           std::to_string(settings.atol.size()) + ") must have the same size");
}

void ErkIntegrator::set_roots(int count, RootFunction roots) {
  roots_ = std::move(roots);
  root_count_ = count;
  g_old_.assign(static_cast<std::size_t>(count), 0.0);
  g_lo_ = g_hi_ = g_mid_ = g_old_;
  roots_found_.assign(static_cast<std::size_t>(count), 0);
  g_previous_ = slope_old_ = slope_new_ = g_old_;
  roots_started_ = false;
  has_previous_ = false;
}

void ErkIntegrator::set_stop_time(double t_stop) {
  has_stop_ = true;
  t_stop_ = t_stop;
}

AdvanceOutcome ErkIntegrator::step() {
  const double t_start = t_;
  if (has_stop_ && t_ >= t_stop_) {
    failure_message_ = "a step was asked for at the stop time t = " + format_exact(t_stop_) + " s";
    return AdvanceOutcome::failed;
  }
  try {
    if (!f_current_) {
      rhs_(t_, y_.data(), f_.data());
      f_current_ = true;
    }
    if (root_count_ > 0 && !roots_started_) {
      evaluate_roots(t_, y_.data(), g_old_);
      roots_started_ = true;
    }
    if (h_ == 0.0) h_ = initial_step();
    if (!advance()) return AdvanceOutcome::failed;
    std::fill(roots_found_.begin(), roots_found_.end(), 0);
    if (root_count_ > 0 && stop_at_root()) return AdvanceOutcome::root;
    return AdvanceOutcome::reached;
  } catch (const std::exception& error) {
    roots_started_ = false;  // g_old_ may be of another time now
    has_previous_ = false;
    failure_message_ = "the right-hand side or root function threw in the step from t = " + format_exact(t_start) +
                       " s: " + error.what();
    return AdvanceOutcome::failed;
  }
}

void ErkIntegrator::evaluate_roots(double t, const double* y, std::vector<double>& g) {
  roots_(t, y, g.data());
  for (int i = 0; i < root_count_; ++i)
    WHIPPLE_THROW_UNLESS(std::isfinite(g[i]), "root function " + std::to_string(i) + " is " + format_exact(g[i]) +
                                                  " at t = " + format_exact(t) + " s");
}

double ErkIntegrator::initial_step() {
  // Hairer's starting step size (Solving ODEs I, Section II.4): the step that a first-order
  // estimate of the local error of order kOrder would allow.
  const double h_max = has_stop_ ? t_stop_ - t_ : std::numeric_limits<double>::infinity();
  double dnf = 0.0, dny = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double sk = atol_[i] + rtol_ * std::abs(y_[i]);
    dnf += (f_[i] / sk) * (f_[i] / sk);
    dny += (y_[i] / sk) * (y_[i] / sk);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : 0.01 * std::sqrt(dny / dnf);
  h = std::min(h, h_max);
  double* y1 = stage(1);
  double* f1 = stage(2);
  for (std::size_t i = 0; i < n_; ++i) y1[i] = y_[i] + h * f_[i];
  try {
    rhs_(t_ + h, y1, f1);
  } catch (const RecoverableCallbackError&) {
    return 0.01 * h;  // even the trial step went too far; the step control lengthens from here
  }
  double der2 = 0.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const double sk = atol_[i] + rtol_ * std::abs(y_[i]);
    der2 += ((f1[i] - f_[i]) / sk) * ((f1[i] - f_[i]) / sk);
  }
  const double der12 = std::max(std::sqrt(der2) / h, std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3) : std::pow(0.01 / der12, 1.0 / kOrder);
  return std::min({100.0 * h, h1, h_max});
}

double ErkIntegrator::stage_sum(const double* weights, int count, std::size_t m) const {
  double sum = 0.0;
  for (int j = 0; j < count; ++j) sum += weights[j] * k_[static_cast<std::size_t>(j) * n_ + m];
  return sum;
}

void ErkIntegrator::stage_state(int i, double h, const double* y_old, double* out) const {
  for (std::size_t m = 0; m < n_; ++m) out[m] = y_old[m] + h * stage_sum(dop853::a[i], i, m);
}

double ErkIntegrator::error_norm(double h) const {
  double err5 = 0.0, err3 = 0.0;
  for (std::size_t m = 0; m < n_; ++m) {
    const double e5 = stage_sum(dop853::e5, dop853::kStages, m);
    const double e3 = stage_sum(dop853::e3, dop853::kStages, m);
    const double sk = atol_[m] + rtol_ * std::max(std::abs(y_[m]), std::abs(y_end_[m]));
    err5 += (e5 / sk) * (e5 / sk);
    err3 += (e3 / sk) * (e3 / sk);
  }
  // The order-5 estimate, damped where the order-3 one is much larger (Hairer's code).
  double denominator = err5 + 0.01 * err3;
  if (denominator <= 0.0) denominator = 1.0;
  return std::abs(h) * err5 * std::sqrt(1.0 / (static_cast<double>(n_) * denominator));
}

bool ErkIntegrator::advance() {
  std::copy(f_.begin(), f_.end(), stage(0));
  has_step_ = false;  // the stages are overwritten now
  bool rejected = false;
  std::string last_refusal;  // what the right-hand side said when it last refused a stage
  for (;;) {
    double h = h_;
    bool reaches_stop = false;
    if (has_stop_ && t_ + 1.01 * h >= t_stop_) {  // a step within 1 % of the stop time ends there
      h = t_stop_ - t_;
      reaches_stop = true;
    }
    // The smallest step: 16 roundoffs of t, or of the stop time (where t is near 0); the
    // remainder to the stop time may be shorter.
    const double h_min = 16.0 * kRoundoff * std::max(std::abs(t_), has_stop_ ? std::abs(t_stop_) : 0.0);
    if (!(h > h_min) && !(reaches_stop && h > 0.0)) {
      failure_message_ = "the step size fell to h = " + format_exact(h) + " s at t = " + format_exact(t_) +
                         " s, below the resolution of t" +
                         (last_refusal.empty() ? "" : " (the last step tried: " + last_refusal + ")");
      return false;
    }
    const double t_new = reaches_stop ? t_stop_ : t_ + h;
    double err = 0.0;
    try {
      for (int i = 1; i < dop853::kStages; ++i) {
        stage_state(i, h, y_.data(), work_.data());
        rhs_(t_ + dop853::c[i] * h, work_.data(), stage(i));
      }
      stage_state(dop853::kStages, h, y_.data(), y_end_.data());
      err = error_norm(h);
      if (std::isfinite(err) && err <= 1.0) rhs_(t_new, y_end_.data(), stage(dop853::kStages));
    } catch (const RecoverableCallbackError& refusal) {  // a state too far out: a shorter step
      last_refusal = refusal.what();
      h_ = h / kMaxShrink;
      rejected = true;
      continue;
    }
    if (!std::isfinite(err)) {
      failure_message_ = "the error estimate of the step from t = " + format_exact(t_) +
                         " s with h = " + format_exact(h) + " s is " + format_exact(err) +
                         " (a right-hand side that is not finite)";
      return false;
    }
    const double fac11 = std::pow(err, 1.0 / kOrder);
    if (err > 1.0) {  // rejected: shrink by at most kMaxShrink
      h_ = h / std::min(kMaxShrink, fac11 / kSafety);
      rejected = true;
      continue;
    }
    double h_new = h / std::clamp(fac11 / kSafety, 1.0 / kMaxGrowth, kMaxShrink);
    if (rejected) h_new = std::min(h_new, h);  // no growth right after a rejection
    if (!reaches_stop) h_ = h_new;
    t_old_ = t_;
    h_last_ = h;
    y_old_.swap(y_);
    y_ = y_end_;
    t_ = t_new;
    std::copy(stage(dop853::kStages), stage(dop853::kStages) + n_, f_.begin());
    has_step_ = true;
    dense_built_ = false;
    ++steps_;
    return true;
  }
}

void ErkIntegrator::build_dense_output() {
  const double h = h_last_;
  for (int i = dop853::kStages + 1; i < dop853::kExtendedStages; ++i) {
    stage_state(i, h, y_old_.data(), work_.data());
    rhs_(t_old_ + dop853::c[i] * h, work_.data(), stage(i));
  }
  // Hairer's contd8: the first three terms from the end points and their slopes, the other
  // four from the stages.
  const double* f_old = stage(0);
  const double* f_new = stage(dop853::kStages);
  for (std::size_t m = 0; m < n_; ++m) {
    const double delta = y_end_[m] - y_old_[m];
    dense_[m] = delta;
    dense_[n_ + m] = h * f_old[m] - delta;
    dense_[2 * n_ + m] = 2.0 * delta - h * (f_new[m] + f_old[m]);
    for (int r = 0; r < 4; ++r)
      dense_[static_cast<std::size_t>(3 + r) * n_ + m] = h * stage_sum(dop853::d[r], dop853::kExtendedStages, m);
  }
  dense_built_ = true;
}

void ErkIntegrator::interpolate(double t, double* y) {
  const double t_end = t_old_ + h_last_;
  WHIPPLE_THROW_UNLESS(has_step_ && t >= t_old_ && t <= std::max(t_end, t_),
                       "ErkIntegrator::interpolate: t = " + format_exact(t) + " s is outside the last step");
  if (!dense_built_) build_dense_output();
  // y_old + x (d0 + (1 - x) (d1 + x (d2 + (1 - x) (d3 + x (d4 + (1 - x) (d5 + x d6)))))).
  const double x = (t - t_old_) / h_last_;
  for (std::size_t m = 0; m < n_; ++m) {
    double sum = 0.0;
    for (int r = 6; r >= 0; --r)
      sum = (sum + dense_[static_cast<std::size_t>(r) * n_ + m]) * (r % 2 == 0 ? x : 1.0 - x);
    y[m] = y_old_[m] + sum;
  }
}

bool ErkIntegrator::stop_at_root() {
  evaluate_roots(t_, y_.data(), g_hi_);
  const double tolerance = 100.0 * kRoundoff * std::max(std::abs(t_), std::abs(h_last_));
  // The bracket [t_lo, t_hi] with the root functions' values at its ends. A component exactly
  // 0 where the step starts is read just after it instead (at 0.1 h, or the tolerance if
  // larger, as SUNDIALS' rootfinding does), so that a crossing later in the step is seen.
  std::vector<double>& g_lo = g_lo_;
  std::vector<double>& g_hi = g_hi_;
  g_lo = g_old_;  // same sizes: no allocation
  double t_lo = t_old_, t_hi = t_;
  if (std::find(g_lo.begin(), g_lo.end(), 0.0) != g_lo.end()) {
    const double t_plus = t_old_ + std::min(std::max(tolerance, 0.1 * h_last_), t_ - t_old_);
    interpolate(t_plus, work_.data());
    evaluate_roots(t_plus, work_.data(), g_mid_);
    for (int i = 0; i < root_count_; ++i)
      if (g_lo[i] == 0.0) g_lo[i] = g_mid_[i];
  }
  bool any = false;
  for (int i = 0; i < root_count_; ++i) any = any || crosses(g_lo[i], g_hi[i]);
  // A component may also change sign and back before another's crossing at the step's end.
  if (dip_inside_step(t_hi, g_hi)) any = true;
  if (!any) {
    g_previous_ = g_old_;
    t_previous_ = t_old_;
    has_previous_ = true;
    g_old_.swap(g_hi_);
    return false;
  }
  // Among the components that change sign over the bracket, the one whose root the secant puts
  // earliest (the largest fraction of the interval after it), or -1 if none changes sign.
  auto earliest = [&] {
    int best = -1;
    double best_fraction = 0.0;
    for (int i = 0; i < root_count_; ++i) {
      if (!changes_sign(g_lo[i], g_hi[i])) continue;
      const double fraction = std::abs(g_hi[i] / (g_hi[i] - g_lo[i]));
      if (fraction > best_fraction) best = i, best_fraction = fraction;
    }
    return best;
  };
  // The Illinois variant of the secant method on the earliest root (as SUNDIALS' rootfinding
  // does: ARKODE's and IDA's user guides, "Rootfinding"), to 100 roundoffs of t.
  int component = earliest();
  int side = 0, previous_side = -1;
  double alpha = 1.0;
  while (component >= 0 && t_hi - t_lo > tolerance) {
    alpha = previous_side == side ? (side == 2 ? 2.0 * alpha : 0.5 * alpha) : 1.0;
    const double g_l = g_lo[component], g_h = g_hi[component];
    double t_mid = t_hi - (t_hi - t_lo) * g_h / (g_h - alpha * g_l);
    // Keep t_mid at least half the tolerance inside the bracket.
    const double margin = (t_hi - t_lo) / tolerance > 5.0 ? 0.1 * (t_hi - t_lo) : 0.5 * tolerance;
    if (t_mid - t_lo < 0.5 * tolerance) t_mid = t_lo + margin;
    if (t_hi - t_mid < 0.5 * tolerance) t_mid = t_hi - margin;
    interpolate(t_mid, work_.data());
    evaluate_roots(t_mid, work_.data(), g_mid_);
    previous_side = side;
    bool zero = false, changes = false;
    for (int i = 0; i < root_count_; ++i) {
      if (g_mid_[i] == 0.0 && g_lo[i] != 0.0) zero = true;
      if (changes_sign(g_lo[i], g_mid_[i])) changes = true;
    }
    if (changes || zero) {
      t_hi = t_mid;
      g_hi = g_mid_;
      if (!changes) break;  // a component is exactly zero at t_mid, none changes sign before it
      side = 1;
    } else {
      t_lo = t_mid;
      g_lo = g_mid_;
      side = 2;
    }
    component = earliest();
  }
  for (int i = 0; i < root_count_; ++i)
    if (crosses(g_lo[i], g_hi[i])) roots_found_[i] = g_hi[i] > g_lo[i] ? 1 : -1;
  if (t_hi != t_) {
    interpolate(t_hi, work_.data());
    y_ = work_;
    t_ = t_hi;
    f_current_ = false;
  }
  g_old_ = g_hi;  // the values at the new t_, where a step from there starts
  return true;
}

bool ErkIntegrator::may_dip(double h) const {
  if (!has_previous_) return true;  // the first step after a start or reset has no curvature to go by
  const double h_previous = t_old_ - t_previous_;
  for (int i = 0; i < root_count_; ++i) {
    if (g_old_[i] == 0.0) continue;  // watched from just after the start instead
    // The second divided difference of the last three ends: a parabola of this curvature
    // through both ends of the step lies up to |g''| h^2 / 8 beyond their chord. Ten times
    // that, for a curvature that grows within the step.
    const double slope = (g_hi_[i] - g_old_[i]) / h, slope_previous = (g_old_[i] - g_previous_[i]) / h_previous;
    const double curvature = 2.0 * (slope - slope_previous) / (h + h_previous);
    if (std::min(std::abs(g_old_[i]), std::abs(g_hi_[i])) < 10.0 * std::abs(curvature) * h * h / 8.0) return true;
  }
  return false;
}

void ErkIntegrator::root_slopes(double t, const double* y, const double* f, const std::vector<double>& g,
                                std::vector<double>& slope) {
  // A forward difference along the flow, y + eps f at t + eps: its error eps g'' / 2 is far
  // below the slope a dip needs.
  const double eps = 1e-6 * h_last_;
  for (std::size_t m = 0; m < n_; ++m) work_[m] = y[m] + eps * f[m];
  evaluate_roots(t + eps, work_.data(), g_mid_);
  for (int i = 0; i < root_count_; ++i) slope[i] = (g_mid_[i] - g[i]) / eps;
}

bool ErkIntegrator::dip_inside_step(double& t_hi, std::vector<double>& g_hi) {
  const double h = h_last_;
  if (!may_dip(h)) return false;
  root_slopes(t_old_, y_old_.data(), stage(0), g_old_, slope_old_);
  root_slopes(t_, y_.data(), f_.data(), g_hi_, slope_new_);
  // Per component, the cubic Hermite interpolant of its values and slopes at the step's ends;
  // where it has an extremum inside the step that crosses zero or comes nearer to zero than
  // half the nearer end, the dense output is looked at there.
  std::vector<double>& candidates = dip_times_;
  candidates.clear();
  for (int i = 0; i < root_count_; ++i) {
    const double g0 = g_old_[i], g1 = g_hi_[i], d0 = h * slope_old_[i], d1 = h * slope_new_[i];
    if (g0 == 0.0 || crosses(g0, g1)) continue;  // a crossing at the ends is bracketed already
    const auto hermite = [&](double x) {
      return g0 * (2 * x * x * x - 3 * x * x + 1) + d0 * (x * x * x - 2 * x * x + x) +
             g1 * (3 * x * x - 2 * x * x * x) + d1 * (x * x * x - x * x);
    };
    // H'(x) = a x^2 + b x + c.
    const double a = 6 * g0 + 3 * d0 - 6 * g1 + 3 * d1, b = -6 * g0 - 4 * d0 + 6 * g1 - 2 * d1, c = d0;
    double extrema[2];
    int count = 0;
    if (a == 0.0) {
      if (b != 0.0) extrema[count++] = -c / b;
    } else if (const double discriminant = b * b - 4 * a * c; discriminant >= 0.0) {
      const double root = std::sqrt(discriminant);
      extrema[count++] = (-b - root) / (2 * a);
      extrema[count++] = (-b + root) / (2 * a);
    }
    for (int j = 0; j < count; ++j) {
      const double x = extrema[j];
      if (!(x > 0.0 && x < 1.0)) continue;
      const double value = hermite(x);
      if (changes_sign(g0, value) || value == 0.0 || std::abs(value) < 0.5 * std::min(std::abs(g0), std::abs(g1)))
        candidates.push_back(t_old_ + x * h);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const double t_probe : candidates) {
    interpolate(t_probe, work_.data());
    evaluate_roots(t_probe, work_.data(), g_mid_);
    bool changes = false;
    for (int i = 0; i < root_count_; ++i) changes = changes || (g_old_[i] != 0.0 && crosses(g_old_[i], g_mid_[i]));
    if (changes) {
      t_hi = t_probe;
      g_hi = g_mid_;
      return true;
    }
  }
  return false;
}

void ErkIntegrator::reset(const double* y) {
  std::copy(y, y + n_, y_.begin());
  f_current_ = false;
  roots_started_ = false;
  has_previous_ = false;
  has_step_ = false;
}

}  // namespace whipple
