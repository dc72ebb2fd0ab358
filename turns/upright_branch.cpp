#include "upright_branch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "eigenvalue_order.hpp"
#include "secant_root.hpp"
#include "turn_jacobian.hpp"
#include "whipple/common/check.hpp"
#include "whipple/linear/brent.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple {
namespace {

/// The characteristic polynomial lambda^n + c[0] lambda^(n-1) + ... + c[n-1] of A by the
/// Faddeev-LeVerrier recursion M_k = A M_(k-1) + c_(k-1) I, c_k = -tr(A M_k) / k.
template <int N>
std::array<double, N> characteristic_polynomial(const Eigen::Matrix<double, N, N>& A) {
  std::array<double, N> c{};
  Eigen::Matrix<double, N, N> M = Eigen::Matrix<double, N, N>::Identity();
  for (int k = 1; k <= N; ++k) {
    const Eigen::Matrix<double, N, N> AM = A * M;
    c[k - 1] = -AM.trace() / k;
    M = AM + c[k - 1] * Eigen::Matrix<double, N, N>::Identity();
  }
  return c;
}

/// The steer's secant method (secant_root.hpp): the first secant over 1e-7 rad (its slope's
/// rounding, eps |f| / 1e-7, far below what the secants need), converged when a step falls
/// within the rounding of x (2 eps |x|, as Brent's method's bracket, linear/brent.hpp), within
/// 0.05 rad of the guess (a quarter of the bracket's reach): beyond, the bracket decides.
constexpr detail::SecantOptions kSteerSecant{.first_step = 1e-7, .reach = 0.05};
bool steer_converged(double step, double delta) {
  return std::abs(step) <=
         2.0 * std::numeric_limits<double>::epsilon() * std::abs(delta) + std::numeric_limits<double>::min();
}

/// The zero of f nearest x0 (f0 = f(x0) != 0): bracketed by steps growing from 1e-4 to 0.2,
/// then Brent's method; nullopt where no sign change lies within 0.2 of x0.
template <class F>
std::optional<double> bracketed_root(F&& f, double x0, double f0) {
  std::optional<std::pair<double, double>> bracket;
  double lo = x0, hi = x0, f_lo = f0, f_hi = f0;
  for (double w = 1e-4; w <= 0.2 && !bracket; w *= 2.0) {
    const double a = x0 - w, b = x0 + w;
    const double fa = f(a), fb = f(b);
    if (std::isnan(fa) || std::isnan(fb)) break;
    if ((fb > 0.0) != (f_hi > 0.0)) {
      bracket = {hi, b};
    } else if ((fa > 0.0) != (f_lo > 0.0)) {
      bracket = {a, lo};
    }
    lo = a, hi = b, f_lo = fa, f_hi = fb;
  }
  if (!bracket) return std::nullopt;
  return brent_root(f, bracket->first, bracket->second);
}

}  // namespace

std::array<double, 4> quartic_of(const Eigen::Matrix4d& A) { return characteristic_polynomial<4>(A); }

Eigen::Matrix4d deflated(const Eigen::Matrix<double, 5, 5>& A) {
  const Eigen::JacobiSVD<Eigen::Matrix<double, 5, 5>> svd(A, Eigen::ComputeFullV);
  const Eigen::Matrix<double, 5, 1> n = svd.matrixV().col(4);
  const Eigen::Matrix<double, 5, 5> Q = Eigen::HouseholderQR<Eigen::Matrix<double, 5, 1>>(n).householderQ();
  const Eigen::Matrix<double, 5, 5> T = Q.transpose() * A * Q;
  return T.bottomRightCorner<4, 4>();
}

double hurwitz_determinant(const std::array<double, 4>& p) {
  return p[0] * p[1] * p[2] - p[2] * p[2] - p[0] * p[0] * p[3];
}

double HeldEigenvalues::scale() const {
  double s = 0.0;
  for (const std::complex<double>& lambda : eigenvalues) s = std::max(s, std::abs(lambda));
  return s;
}

UprightBranch::UprightBranch(const WhippleModel& model, HeldQuantity held, DifferentiationMethod method)
    : equations_(model), held_(held), method_(method) {}

HeldEigenvalues UprightBranch::held_eigenvalues(const SteadyTurn& turn) const {
  HeldEigenvalues h;
  if (held_ == HeldQuantity::steer_torque) {
    const Eigen::Matrix4d A = deflated(torque_held_matrix(turn_jacobian(model(), turn, method_)));
    const Eigen::EigenSolver<Eigen::Matrix4d> eigen(A, false);
    WHIPPLE_THROW_UNLESS(eigen.info() == Eigen::Success,
                         "the eigenvalues of the turn's linearization did not converge");
    for (int i = 0; i < 4; ++i) h.eigenvalues[i] = eigen.eigenvalues()[i];
    sort_eigenvalues(h.eigenvalues);
    h.stable = all_decay(h.eigenvalues);
    h.p = quartic_of(A);
  } else {
    const SpeedHeldStability s = speed_held_stability(model(), turn, method_);
    h.T_thetaR = s.T_thetaR;
    h.eigenvalues = s.eigenvalues;  // sorted by decreasing real part as the map's
    h.stable = s.stable;
    h.p = quartic_of(s.A);
  }
  return h;
}

std::optional<BranchTurn> UprightBranch::at(double v, double phi, double delta_guess) const {
  const double theta_R_dot = v / model().geometry().rR;
  const double s = theta_R_dot * theta_R_dot;
  TurnCoefficientsAlongPath path(equations_);  // each pitch solved from the last one's
  std::optional<TurnCoefficients> last;        // at the steer last evaluated, last_delta
  double last_delta = std::nan("");
  const auto residual = [&](double delta) {
    last.reset();
    try {
      last = path.at(phi, delta, true);
      last_delta = delta;
      return speed_turn_residual(*last, s);
    } catch (const NoConfigurationError&) {
      return std::nan("");
    }
  };
  const double f0 = residual(delta_guess);
  if (std::isnan(f0)) return std::nullopt;
  std::optional<double> delta =
      f0 == 0.0 ? delta_guess : detail::secant_root(residual, delta_guess, f0, kSteerSecant, steer_converged);
  if (!delta) delta = bracketed_root(residual, delta_guess, f0);
  if (!delta) return std::nullopt;
  try {
    const TurnCoefficients c = last && last_delta == *delta ? *last : equations_.at(phi, *delta, true);
    BranchTurn b{steady_turn_state(model(), phi, *delta, v, turn_steer_torque(c, s)), {}};
    b.held = held_eigenvalues(b.turn);
    return b;
  } catch (const NoConfigurationError&) {
    return std::nullopt;
  }
}

}  // namespace whipple
