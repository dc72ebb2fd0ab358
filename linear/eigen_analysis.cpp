#include "whipple/linear/eigen_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "whipple/common/check.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {
namespace {

using Complex = std::complex<double>;
using Roots = std::array<Complex, 4>;
using Slots = std::array<int, 4>;  // slot k holds root slots[k]

// P(s) = M s^2 + v C1 s + K, the matrix of (6.5), with K = g K0 + v^2 K2.
Eigen::Matrix2cd characteristic_matrix(const LinearModel& m, const Eigen::Matrix2d& K, double v, Complex s) {
  return (m.M.cast<Complex>() * s + m.C1.cast<Complex>() * v) * s + K.cast<Complex>();
}

// One Newton step on det P(s) (6.5), kept only if it lowers |det P|: it removes most of the
// rounding of the Schur iteration and is inert near multiple roots, where |det P'| ~ 0.
Complex polish(const LinearModel& m, const Eigen::Matrix2d& K, double v, Complex s) {
  const Eigen::Matrix2cd P = characteristic_matrix(m, K, v, s);
  const Eigen::Matrix2cd dP = m.M.cast<Complex>() * (2.0 * s) + m.C1.cast<Complex>() * v;
  const Complex f = P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0);
  const Complex df = P(0, 0) * dP(1, 1) + dP(0, 0) * P(1, 1) - P(0, 1) * dP(1, 0) - dP(0, 1) * P(1, 0);
  if (f == 0.0 || df == 0.0) return s;
  Complex s1 = s - f / df;
  if (s.imag() == 0.0) s1.imag(0.0);  // a real root of a real polynomial stays real
  const Eigen::Matrix2cd P1 = characteristic_matrix(m, K, v, s1);
  const Complex f1 = P1(0, 0) * P1(1, 1) - P1(0, 1) * P1(1, 0);
  return std::abs(f1) < std::abs(f) && std::isfinite(s1.real()) ? s1 : s;
}

// The four roots of (6.5) at v: real ones with imaginary part exactly 0, complex ones in
// exact conjugate pairs.
Roots roots(const LinearModel& m, double v, double g) {
  const std::optional<Eigen::Vector4cd> values = eigenvalues_4x4(state_matrix(m, v, g));
  // A model or speed that is not finite, which a caller can pass.
  WHIPPLE_THROW_UNLESS(values.has_value(),
                       "eigen_analysis: Eigen's EigenSolver did not converge on the state matrix "
                       "A(v, g) at v = " +
                           format_exact(v) + " m/s, g = " + format_exact(g) +
                           " N/kg (is every entry of the model finite?)");
  const Eigen::Matrix2d K = g * m.K0 + v * v * m.K2;
  Roots r;
  for (int k = 0; k < 4; ++k) r[k] = (*values)[k];
  for (int k = 0; k < 4; ++k) {
    if (r[k].imag() < 0.0) continue;  // set from its partner below
    const bool pair = r[k].imag() > 0.0;
    r[k] = polish(m, K, v, r[k]);
    if (pair) {
      // At a double real root (v = v_d) the step may cross the real axis: the conjugate is
      // the same root of the real polynomial, and keeps the pair's member with Im >= 0.
      if (r[k].imag() < 0.0) r[k] = std::conj(r[k]);
      // Eigen stores a conjugate pair in neighbouring entries
      const int partner = (k + 1 < 4 && r[k + 1].imag() < 0.0) ? k + 1 : k - 1;
      r[partner] = std::conj(r[k]);
    }
  }
  return r;
}

// Insertion sort of the first n indices (std::sort on 4 elements trips a false
// -Warray-bounds in GCC 12's introsort).
void sort_by_real_part_descending(const Roots& r, std::array<int, 4>& index, int n) {
  for (int i = 1; i < n; ++i)
    for (int j = i; j > 0 && r[index[j]].real() > r[index[j - 1]].real(); --j) std::swap(index[j], index[j - 1]);
}

// Slot order and modes at v >= 0 (see Mode and EigenAnalysis). Real roots of a
// one-parameter family keep their order between merges, so ordering them by value
// follows the branches.
void classify(const Roots& r, Slots& slots, std::array<Mode, 4>& modes) {
  std::array<int, 4> real{}, upper{};
  int n_real = 0, n_upper = 0;
  for (int k = 0; k < 4; ++k) {
    if (r[k].imag() == 0.0)
      real[n_real++] = k;
    else if (r[k].imag() > 0.0)
      upper[n_upper++] = k;
  }
  // roots() gives real roots and exact conjugate pairs, so these are all four roots.
  WHIPPLE_THROW_UNLESS(n_real + 2 * n_upper == 4,
                       "eigen_analysis: the roots of (6.5) are no set of real roots and conjugate pairs");
  auto conj_of = [&](int k) {
    for (int j = 0; j < 4; ++j)
      if (j != k && r[j] == std::conj(r[k])) return j;
    return k;  // unreachable: roots() makes exact pairs
  };
  sort_by_real_part_descending(r, real, n_real);
  sort_by_real_part_descending(r, upper, n_upper);
  using enum Mode;
  if (n_real == 4) {
    // Two inverted-pendulum pairs: falling roots r1 (s1 pair), r0 (s2 pair); stable r2, r3.
    slots = {real[1], real[0], real[2], real[3]};
    modes = {capsize, castering, capsize, castering};
  } else if (n_real == 2 && r[real[1]].real() > r[upper[0]].real()) {
    // The stable roots merged first (capsize-castering oscillation); falling roots real.
    slots = {real[1], real[0], upper[0], conj_of(upper[0])};
    modes = {capsize, castering, capsize, castering};
  } else if (n_real == 2) {
    slots = {upper[0], conj_of(upper[0]), real[0], real[1]};
    modes = {weave, weave, capsize, castering};
  } else {
    // Two oscillatory pairs: the weave (larger real part) and the capsize-castering pair.
    slots = {upper[0], conj_of(upper[0]), upper[1], conj_of(upper[1])};
    modes = {weave, weave, capsize, castering};
  }
}

// Null vector of P(lambda), stacked as (q, lambda q): the eigenvector of A for lambda.
Eigen::Vector4cd eigenvector(const LinearModel& m, const Eigen::Matrix2d& K, double v, Complex lambda) {
  const Eigen::Matrix2cd P = characteristic_matrix(m, K, v, lambda);
  const int row = P.row(0).squaredNorm() >= P.row(1).squaredNorm() ? 0 : 1;
  Eigen::Vector2cd q(-P(row, 1), P(row, 0));
  if (q.squaredNorm() == 0.0) q = Eigen::Vector2cd(1.0, 0.0);  // P = 0: any q is null
  Eigen::Vector4cd x;
  x << q, lambda * q;
  int largest = 0;
  x.cwiseAbs().maxCoeff(&largest);
  x *= std::conj(x[largest]) / std::abs(x[largest]);
  x /= x.norm();
  x[largest] = x[largest].real();  // exactly real after the phase rotation
  return x;
}

double squared_distance(const EigenAnalysis& a, const EigenAnalysis& b, int ka, int kb) {
  return std::norm(a.pairs[ka].value - b.pairs[kb].value);
}

// The permutation p of b's slots that best continues a's: slot k of a goes on as slot p[k]
// of b. Least total squared distance; the identity wins ties (conjugate pairs forming from
// two real roots are equidistant from both).
Slots best_assignment(const EigenAnalysis& a, const EigenAnalysis& b, double& identity_cost, double& best_cost) {
  Slots p{0, 1, 2, 3}, best = p;
  identity_cost = 0.0;
  for (int k = 0; k < 4; ++k) identity_cost += squared_distance(a, b, k, k);
  best_cost = identity_cost;
  while (std::next_permutation(p.begin(), p.end())) {
    double cost = 0.0;
    for (int k = 0; k < 4; ++k) cost += squared_distance(a, b, k, p[k]);
    if (cost < best_cost) best_cost = cost, best = p;
  }
  // Rounding margin: costs are sums of squared differences of roots of size `scale`.
  double scale = 0.0;
  for (const auto& e : a.pairs) scale = std::max(scale, std::abs(e.value));
  if (identity_cost <= best_cost + 64.0 * std::numeric_limits<double>::epsilon() * scale * scale) return {0, 1, 2, 3};
  return best;
}

// Whether every root moves less than half the distance to its nearest other root.
bool well_separated(const EigenAnalysis& a, const EigenAnalysis& b) {
  for (int k = 0; k < 4; ++k) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 4; ++j)
      if (j != k) nearest = std::min(nearest, std::abs(a.pairs[k].value - a.pairs[j].value));
    if (std::abs(a.pairs[k].value - b.pairs[k].value) >= 0.5 * nearest) return false;
  }
  return true;
}

// How the slots of `a` continue into those of `b` (single-speed orders), refining the
// interval by bisection where the coarse match is ambiguous.
Slots track(const LinearModel& m, double g, const EigenAnalysis& a, const EigenAnalysis& b, int depth) {
  double identity_cost = 0.0, best_cost = 0.0;
  const Slots coarse = best_assignment(a, b, identity_cost, best_cost);
  const bool identity = coarse == Slots{0, 1, 2, 3};
  constexpr int kMaxDepth = 30;  // 2^-30 of the step: ~1e-9 relative
  if ((identity && well_separated(a, b)) || depth >= kMaxDepth || a.v == b.v) return coarse;
  const EigenAnalysis mid = eigen_analysis(m, 0.5 * (a.v + b.v), g);
  const Slots first = track(m, g, a, mid, depth + 1);
  const Slots second = track(m, g, mid, b, depth + 1);
  Slots composed;
  for (int k = 0; k < 4; ++k) composed[k] = second[first[k]];
  return composed;
}

}  // namespace

std::optional<Eigen::Vector4cd> eigenvalues_4x4(const Eigen::Matrix4d& A) {
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(A, false);
  if (solver.info() != Eigen::Success) return std::nullopt;
  return solver.eigenvalues();
}

std::optional<EigenDecomposition4x4> eigen_decomposition_4x4(const Eigen::Matrix4d& A) {
  const Eigen::EigenSolver<Eigen::Matrix4d> solver(A, true);
  if (solver.info() != Eigen::Success) return std::nullopt;
  EigenDecomposition4x4 d{solver.eigenvalues(), solver.eigenvectors(), {}};
  const Eigen::PartialPivLU<Eigen::Matrix4cd> lu(d.V);
  if (!(lu.rcond() > 1e-12)) return std::nullopt;
  d.V_inverse = lu.inverse();
  return d;
}

EigenAnalysis eigen_analysis(const LinearModel& model, double v, double g) {
  const Roots r = roots(model, v, g);
  // Classify on the v >= 0 side: at v < 0 the roots are the negatives of those at -v
  // (time reversal, section 6(b)), so negate, classify, and mirror the slots back.
  const bool mirrored = std::signbit(v);
  Roots classified = r;
  if (mirrored)
    for (Complex& z : classified) z = -z;
  Slots slots{};
  std::array<Mode, 4> modes{};
  classify(classified, slots, modes);
  const Eigen::Matrix2d K = g * model.K0 + v * v * model.K2;
  EigenAnalysis result;
  result.v = v;
  for (int k = 0; k < 4; ++k) {
    const int slot = mirrored ? (k + 2) % 4 : k;
    const Complex lambda = r[slots[k]];
    result.pairs[slot] = {lambda, eigenvector(model, K, v, lambda), modes[k]};
  }
  return result;
}

std::vector<EigenAnalysis> eigen_sweep(const LinearModel& model, std::span<const double> speeds, double g) {
  std::vector<EigenAnalysis> out;
  out.reserve(speeds.size());
  Slots order{0, 1, 2, 3};  // tracked slot k = single-speed slot order[k]
  EigenAnalysis previous;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const EigenAnalysis current = eigen_analysis(model, speeds[i], g);
    if (i > 0) {
      const Slots step = track(model, g, previous, current, 0);
      Slots next;
      for (int k = 0; k < 4; ++k) next[k] = step[order[k]];
      order = next;
    }
    EigenAnalysis tracked = current;
    for (int k = 0; k < 4; ++k) tracked.pairs[k] = current.pairs[order[k]];
    out.push_back(tracked);
    previous = current;
  }
  return out;
}

}  // namespace whipple
