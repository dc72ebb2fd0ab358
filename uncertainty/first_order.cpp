#include "whipple/uncertainty/first_order.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include <ceres/jet.h>
#include <Eigen/Core>
#include <Eigen/LU>  // determinant(), inverse()

#include "whipple/common/check.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/linear/characteristic_polynomial.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::uncertainty {
namespace {

// Derivative slots of the Jet: 0..25 the parameter fields, then the unknowns of a root.
constexpr int kSpeedSlot = static_cast<int>(kParameterCount);     // v
constexpr int kRootSlot = static_cast<int>(kParameterCount) + 1;  // s, an eigenvalue
using Jet = ceres::Jet<double, kParameterCount + 2>;

// (6.5)'s coefficients as polynomials in v, with their derivatives by every parameter.
BasicSpeedPolynomials<Jet> jet_polynomials(const BicycleParameters& p) {
  BasicBicycleParameters<Jet> seeded;
  for (std::size_t i = 0; i < kParameterCount; ++i)
    seeded.*kParameterMembers<Jet>[i] = Jet(p.*kParameterMembers<double>[i], static_cast<int>(i));
  return speed_polynomials(linear_model(seeded), seeded.g);
}

// P(s) = sum a_k s^k and dP/ds, by Horner's rule.
template <class S>
S polynomial(const BasicQuarticCoefficients<Jet>& a, const S& s) {
  S p(a[4]);
  for (int k = 3; k >= 0; --k) p = p * s + a[k];
  return p;
}
template <class S>
S polynomial_slope(const BasicQuarticCoefficients<Jet>& a, const S& s) {
  S p(4.0 * a[4]);
  for (int k = 3; k >= 1; --k) p = p * s + double(k) * a[k];
  return p;
}

FirstOrderValue with_sigma(double value, const ParameterGradient& gradient, const ParameterSet& set) {
  return {value, gradient, standard_uncertainty(gradient, set)};
}

// A simple root x of F(x, p) = 0, F's derivative by x in `slot`: dx/dp = -F_p / F_x.
FirstOrderValue simple_root(double x, const Jet& F, int slot, const ParameterSet& set, const char* name) {
  const double F_x = F.v[slot];
  WHIPPLE_THROW_UNLESS(
      F_x != 0.0 && std::isfinite(F_x),
      std::string(name) + " = " + format_exact(x) + " is no simple root of its equation: no first-order uncertainty");
  ParameterGradient gradient;
  for (std::size_t i = 0; i < kParameterCount; ++i) gradient[i] = -F.v[i] / F_x;
  return with_sigma(x, gradient, set);
}

// (lambda_d, v_d) from P = dP/ds = 0: J (ds, dv) = -(P_p, P_sp) with J = d(P, P_s)/d(s, v).
void double_root(const BasicSpeedPolynomials<Jet>& k, double s, double v, const ParameterSet& set,
                 CriticalSpeedUncertainty& out) {
  const Jet v_jet(v, kSpeedSlot), s_jet(s, kRootSlot);
  const BasicQuarticCoefficients<Jet> a = quartic_coefficients(k, v_jet);
  const Jet F = polynomial(a, s_jet), F_s = polynomial_slope(a, s_jet);
  Eigen::Matrix2d J;
  J << F.v[kRootSlot], F.v[kSpeedSlot], F_s.v[kRootSlot], F_s.v[kSpeedSlot];
  const double det = J.determinant();
  WHIPPLE_THROW_UNLESS(det != 0.0 && std::isfinite(det),
                       "v_d = " + format_exact(v) + " is no regular double root of (6.5): no first-order uncertainty");
  const Eigen::Matrix2d J_inv = J.inverse();
  ParameterGradient ds, dv;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const Eigen::Vector2d d = -J_inv * Eigen::Vector2d(F.v[i], F_s.v[i]);
    ds[i] = d(0);
    dv[i] = d(1);
  }
  out.lambda_d = with_sigma(s, ds, set);
  out.v_d = with_sigma(v, dv, set);
}

// Appendix A branches where the front assembly is massless (A 9) and where a wheel has no
// radius (A 18): the values there are right, their derivatives by the fields that decide
// the branch are not. Refuse a sigma on those fields.
void require_differentiable(const ParameterSet& set) {
  const BicycleParameters& p = set.values;
  const auto sigma = [&](double BicycleParameters::*member) { return set.uncertainty(member).value_or(0.0) > 0.0; };
  if (p.mH + p.mF == 0.0 && (sigma(&BicycleParameters::mH) || sigma(&BicycleParameters::mF)))
    throw InputError(set.name +
                     ": mH, mF: no first-order uncertainty for a massless front assembly "
                     "(mA = 0, (A 9)) with a sigma on its mass");
  for (const auto& [r, Iyy, fields] : {std::tuple{&BicycleParameters::rR, &BicycleParameters::IRyy, "rR, IRyy"},
                                       std::tuple{&BicycleParameters::rF, &BicycleParameters::IFyy, "rF, IFyy"}})
    if (p.*r == 0.0 && (sigma(r) || sigma(Iyy)))
      throw InputError(set.name + ": " + fields +
                       ": no first-order uncertainty for a wheel of zero radius "
                       "((A 18): S = 0) with a sigma on its radius or axial inertia");
}

}  // namespace

double standard_uncertainty(const ParameterGradient& gradient, const ParameterSet& set) {
  double variance = 0.0;
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const double term = gradient[i] * set.uncertainties[i].value_or(0.0);
    variance += term * term;  // independent parameters (GUM 5.1.2)
  }
  return std::sqrt(variance);
}

CriticalSpeedUncertainty critical_speed_uncertainty(const ParameterSet& set, const CriticalSpeedSearch& search) {
  require_differentiable(set);
  const CriticalSpeeds speeds = critical_speeds(linear_model(set.values), set.values.g, search);
  const BasicSpeedPolynomials<Jet> k = jet_polynomials(set.values);
  CriticalSpeedUncertainty out;
  if (speeds.v_c) {
    const Jet a0 = quartic_coefficients(k, Jet(*speeds.v_c, kSpeedSlot))[0];  // (6.5) at s = 0
    out.v_c = simple_root(*speeds.v_c, a0, kSpeedSlot, set, "v_c");
  }
  if (speeds.v_w) {
    const Jet v(*speeds.v_w, kSpeedSlot);
    out.v_w = simple_root(*speeds.v_w, hurwitz_over_v2(k, v), kSpeedSlot, set, "v_w");
    const BasicQuarticCoefficients<Jet> a = quartic_coefficients(k, v);
    const Jet omega = sqrt(a[1] / a[3]);  // a1 - a3 omega^2 = 0 at lambda = i omega
    ParameterGradient gradient;
    for (std::size_t i = 0; i < kParameterCount; ++i)
      gradient[i] = omega.v[i] + omega.v[kSpeedSlot] * out.v_w->gradient[i];
    out.omega_w = with_sigma(*speeds.omega_w, gradient, set);
  }
  if (speeds.v_d && speeds.lambda_d) double_root(k, *speeds.lambda_d, *speeds.v_d, set, out);
  return out;
}

std::vector<EigenUncertaintyAnalysis> eigen_uncertainty(const ParameterSet& set, std::span<const double> speeds) {
  require_differentiable(set);
  const BasicSpeedPolynomials<Jet> k = jet_polynomials(set.values);
  const std::vector<EigenAnalysis> sweep = eigen_sweep(linear_model(set.values), speeds, set.values.g);
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::vector<EigenUncertaintyAnalysis> out;
  out.reserve(sweep.size());
  for (const EigenAnalysis& analysis : sweep) {
    const BasicQuarticCoefficients<Jet> a = quartic_coefficients(k, Jet(analysis.v));
    EigenUncertaintyAnalysis row{analysis.v, {}};
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const std::complex<double> s = analysis.pairs[slot].value;
      EigenvalueUncertainty& e = row.pairs[slot];
      e.value = s;
      e.mode = analysis.pairs[slot].mode;
      // dlambda/dp = -(dP/dp)/(dP/ds) at the simple root s (the implicit-function theorem).
      std::complex<double> P_s = 4.0 * a[4].a;
      double P_s_terms = 4.0 * std::abs(a[4].a);  // sum_j j |a_j| |s|^(j-1): P_s's scale
      for (int j = 3; j >= 1; --j) {
        P_s = P_s * s + double(j) * a[j].a;
        P_s_terms = P_s_terms * std::abs(s) + double(j) * std::abs(a[j].a);
      }
      for (std::size_t i = 0; i < kParameterCount; ++i) {
        std::complex<double> P_p = a[4].v[i];
        for (int j = 3; j >= 0; --j) P_p = P_p * s + a[j].v[i];
        const std::complex<double> d = -P_p / P_s;
        e.d_real[i] = d.real();
        e.d_imag[i] = d.imag();
      }
      // A root double to 6 digits (|dP/ds| below 1e-6 of its terms; v_d, a low-speed merge):
      // there the expansion does not exist, whatever rounding leaves of dP/ds.
      const bool simple = std::abs(P_s) > 1e-6 * P_s_terms && std::isfinite(std::abs(P_s));
      e.sigma_real = simple ? standard_uncertainty(e.d_real, set) : kInfinity;
      e.sigma_imag = simple ? standard_uncertainty(e.d_imag, set) : kInfinity;
    }
    out.push_back(row);
  }
  return out;
}

}  // namespace whipple::uncertainty
