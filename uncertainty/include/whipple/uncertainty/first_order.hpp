// First-order propagation of the parameters' standard uncertainties (independent, as the
// measured files give them, data/bicycles/README.md) to the critical speeds and the
// eigenvalues of the linearized model: sigma_y^2 = sum_i (dy/dp_i)^2 sigma_i^2 (the law of
// propagation of uncertainty, JCGM 100:2008 (GUM) 5.1.2), with exact derivatives dy/dp_i
// from forward-mode ceres::Jet through Appendix A and (6.5), and the implicit-function
// theorem for the quantities that are roots (the critical speeds, the eigenvalues).
#pragma once

#include <array>
#include <complex>
#include <optional>
#include <span>
#include <vector>

#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/mode.hpp"

namespace whipple::uncertainty {

/// dy/dp_i for the 26 parameter fields, in kParameterFields order.
using ParameterGradient = std::array<double, kParameterCount>;

/// A quantity with its first-order standard uncertainty.
struct FirstOrderValue {
  double value{};                ///< the quantity at the nominal parameters
  ParameterGradient gradient{};  ///< its exact derivatives with respect to the parameters
  double sigma{};                ///< sqrt(sum_i (gradient_i sigma_i)^2); 0 where no sigma is known
};

/// The critical speeds (critical_speeds.hpp) with their first-order uncertainties; absent
/// where the bicycle has no such speed.
struct CriticalSpeedUncertainty {
  std::optional<FirstOrderValue> v_d;       ///< [m/s]
  std::optional<FirstOrderValue> v_w;       ///< [m/s]
  std::optional<FirstOrderValue> v_c;       ///< [m/s]
  std::optional<FirstOrderValue> lambda_d;  ///< the double root at v_d [1/s]
  std::optional<FirstOrderValue> omega_w;   ///< the weave frequency at v_w [1/s]
};

/// Each of `speeds` of critical_speeds(linear_model(set.values), set.values.g, search) with
/// its derivatives: v_c from a0(v, p) = 0, v_w from the Hurwitz determinant H(v, p) = 0,
/// (lambda_d, v_d) from P(s, v, p) = dP/ds(s, v, p) = 0, each by dx/dp = -(dF/dx)^-1 dF/dp;
/// omega_w = sqrt(a1 / a3) at v_w with v_w's dependence included.
/// @throws ComputationError where a root is singular in its unknown (dF/dx = 0: a critical
///   speed where two events coincide), as critical_speeds; InputError for a sigma on a field
///   where Appendix A branches (mH, mF of a massless front assembly; r, Iyy of a wheel of
///   zero radius), whose derivatives do not exist there.
CriticalSpeedUncertainty critical_speed_uncertainty(const ParameterSet& set, const CriticalSpeedSearch& search = {});

/// One eigenvalue with the first-order uncertainty of its real and imaginary parts.
struct EigenvalueUncertainty {
  std::complex<double> value;  ///< lambda [1/s]
  Mode mode{};                 ///< as eigen_analysis.hpp names it
  /// d Re(lambda)/dp and d Im(lambda)/dp: dlambda/dp = -(dP/dp)/(dP/ds) at s = lambda
  ParameterGradient d_real{}, d_imag{};
  /// Standard uncertainties of Re and Im. Infinite at a root double to 6 digits (|dP/ds|
  /// below 1e-6 of the sum of its terms: at v_d), where a first-order expansion does not
  /// exist; large near one.
  double sigma_real{}, sigma_imag{};
};

/// The four eigenvalues at one speed, in the tracked slot order of eigen_sweep.
struct EigenUncertaintyAnalysis {
  double v{};                                  ///< forward speed [m/s]
  std::array<EigenvalueUncertainty, 4> pairs;  ///< slot order of eigen_analysis.hpp
};

/// The eigenvalues of eigen_sweep(linear_model(set.values), speeds, set.values.g) with their
/// first-order uncertainties. @throws ComputationError as eigen_sweep; InputError as
/// critical_speed_uncertainty.
std::vector<EigenUncertaintyAnalysis> eigen_uncertainty(const ParameterSet& set, std::span<const double> speeds);

/// sqrt(sum_i (gradient_i sigma_i)^2) with the known sigmas of `set` (0 where unknown).
double standard_uncertainty(const ParameterGradient& gradient, const ParameterSet& set);

}  // namespace whipple::uncertainty
