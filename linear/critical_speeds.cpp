#include "whipple/linear/critical_speeds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "whipple/linear/brent.hpp"
#include "whipple/linear/characteristic_polynomial.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int weave_count(const EigenAnalysis& e) {
  return static_cast<int>(
      std::count_if(e.pairs.begin(), e.pairs.end(), [](const Eigenpair& p) { return p.mode == Mode::weave; }));
}

double weave_real_part(const EigenAnalysis& e) {
  for (const Eigenpair& p : e.pairs)
    if (p.mode == Mode::weave) return p.value.real();
  return 0.0;  // callers check weave_count first
}

// Discriminant of a4 s^4 + a3 s^3 + a2 s^2 + a1 s + a0: zero where two roots coincide.
double discriminant(const QuarticCoefficients& k) {
  const double a = k[4], b = k[3], c = k[2], d = k[1], e = k[0];
  return 256 * a * a * a * e * e * e - 192 * a * a * b * d * e * e - 128 * a * a * c * c * e * e +
         144 * a * a * c * d * d * e - 27 * a * a * d * d * d * d + 144 * a * b * b * c * e * e -
         6 * a * b * b * d * d * e - 80 * a * b * c * c * d * e + 18 * a * b * c * d * d * d +
         16 * a * c * c * c * c * e - 4 * a * c * c * c * d * d - 27 * b * b * b * b * e * e +
         18 * b * b * b * c * d * e - 4 * b * b * b * d * d * d - 4 * b * b * c * c * c * e + b * b * c * c * d * d;
}

// Newton's method on f(s, v) = 0, df/ds(s, v) = 0 (a double real root of (6.5)).
void polish_double_root(const CharacteristicPolynomial& poly, double& s, double& v) {
  for (int iteration = 0; iteration < 8; ++iteration) {
    const QuarticCoefficients a = poly.coefficients(v);
    const QuarticCoefficients da = poly.speed_derivatives(v);
    double f = 0, fs = 0, fss = 0, fv = 0, fsv = 0;
    for (int k = 4; k >= 0; --k) {
      f = f * s + a[k];
      fv = fv * s + da[k];
    }
    for (int k = 4; k >= 1; --k) {
      fs = fs * s + k * a[k];
      fsv = fsv * s + k * da[k];
    }
    for (int k = 4; k >= 2; --k) fss = fss * s + k * (k - 1) * a[k];
    // J = [[fs, fv], [fss, fsv]], solve J (ds, dv) = -(f, fs)
    const double det = fs * fsv - fv * fss;
    if (det == 0.0 || !std::isfinite(det)) return;
    const double ds = -(f * fsv - fv * fs) / det;
    const double dv = -(fs * fs - fss * f) / det;
    s += ds;
    v += dv;
    if (std::abs(dv) <= 1e-16 * std::abs(v) && std::abs(ds) <= 1e-16 * std::abs(s)) return;
  }
}

std::optional<double> capsize_speed(const LinearModel& model, double g, const CharacteristicPolynomial& poly,
                                    const CriticalSpeedSearch& search) {
  // a0(v) = det(g K0 + v^2 K2) = d0 + e0 u + f0 u^2 with u = v^2: a quadratic in u.
  const SpeedPolynomials& k = poly.speed_polynomials();
  const double d0 = k.d0, e = k.e0, f0 = k.f0;
  std::array<double, 2> u{kNaN, kNaN};
  if (f0 == 0.0) {
    if (e != 0.0) u[0] = -d0 / e;
  } else {
    const double disc = e * e - 4.0 * f0 * d0;
    if (disc >= 0.0) {
      const double q = -0.5 * (e + std::copysign(std::sqrt(disc), e));
      u = {q / f0, q != 0.0 ? d0 / q : kNaN};
    }
  }
  std::optional<double> best;
  for (double uk : u) {
    if (!(uk > 0.0)) continue;
    double v = std::sqrt(uk);
    if (v > search.v_max) continue;
    // One Newton step on a0(v), kept if it lowers |a0|.
    const double a0 = poly.coefficients(v)[0];
    const double da0 = poly.speed_derivatives(v)[0];
    if (da0 != 0.0) {
      const double v1 = v - a0 / da0;
      if (std::abs(poly.coefficients(v1)[0]) < std::abs(a0)) v = v1;
    }
    // Only the capsize root's crossing counts: the root nearest 0 there must be capsize.
    const EigenAnalysis e_at = eigen_analysis(model, v, g);
    const Eigenpair* nearest = &e_at.pairs[0];
    for (const Eigenpair& p : e_at.pairs)
      if (std::abs(p.value) < std::abs(nearest->value)) nearest = &p;
    if (nearest->mode != Mode::capsize || nearest->value.imag() != 0.0) continue;
    if (!best || v < *best) best = v;
  }
  return best;
}

}  // namespace

std::optional<std::pair<double, double>> CriticalSpeeds::self_stable_range() const {
  if (v_w && v_c && *v_w < *v_c) return std::pair{*v_w, *v_c};
  return std::nullopt;
}

CriticalSpeeds critical_speeds(const LinearModel& model, double g, const CriticalSpeedSearch& search) {
  const CharacteristicPolynomial poly(model, g);
  const SpeedPolynomials& k = poly.speed_polynomials();
  CriticalSpeeds out;
  out.v_c = capsize_speed(model, g, poly, search);

  const auto n = static_cast<int>(std::ceil(search.v_max / search.step));
  auto grid = [&](int i) { return std::min(i * search.step, search.v_max); };
  double disc_prev = discriminant(poly.coefficients(0.0));
  double hurwitz_prev = hurwitz_over_v2(k, 0.0);
  for (int i = 1; i <= n && !(out.v_d && out.v_w); ++i) {
    const double lo = grid(i - 1), hi = grid(i);
    const double disc = discriminant(poly.coefficients(hi));
    const double hurwitz = hurwitz_over_v2(k, hi);
    const bool disc_change = (disc_prev > 0.0) != (disc > 0.0) || disc == 0.0;
    const bool hurwitz_change = (hurwitz_prev > 0.0) != (hurwitz > 0.0) || hurwitz == 0.0;
    if ((disc_change && !out.v_d) || (hurwitz_change && !out.v_w)) {
      const EigenAnalysis below = eigen_analysis(model, lo, g);
      const EigenAnalysis above = eigen_analysis(model, hi, g);
      if (disc_change && !out.v_d && weave_count(below) == 0 && weave_count(above) == 2) {
        double v = brent_root([&](double x) { return discriminant(poly.coefficients(x)); }, lo, hi);
        double s = 0.5 * (below.pairs[0].value.real() + below.pairs[1].value.real());
        double s_polished = s, v_polished = v;
        polish_double_root(poly, s_polished, v_polished);
        if (v_polished >= lo && v_polished <= hi && std::isfinite(s_polished)) {
          s = s_polished;
          v = v_polished;
        }
        out.v_d = v;
        out.lambda_d = s;
      }
      if (hurwitz_change && !out.v_w && weave_count(below) == 2 && weave_count(above) == 2 &&
          weave_real_part(below) > 0.0 && weave_real_part(above) <= 0.0) {
        const double v = brent_root([&](double x) { return hurwitz_over_v2(k, x); }, lo, hi);
        const QuarticCoefficients a = poly.coefficients(v);
        out.v_w = v;
        out.omega_w = std::sqrt(a[1] / a[3]);  // a1 - a3 omega^2 = 0 at lambda = i omega
      }
    }
    disc_prev = disc;
    hurwitz_prev = hurwitz;
  }
  return out;
}

}  // namespace whipple
