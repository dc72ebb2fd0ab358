// inertia_violations() of whipple/core/validate_parameters.hpp: the bodies that
// ValidationOptions::accept_measured_inertia lets through, with the standard deviation of
// their excess over the triangle inequality.
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include "principal_moments.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple {

namespace {

using P = BicycleParameters;

// One entry of a body's tensor and the derivative of the excess with respect to it.
struct Sensitivity {
  double P::*member;
  double derivative;
};

// First order, the entries independent: sigma_e^2 = sum (de/dx_i sigma_i)^2; std::nullopt if
// an entry has no known uncertainty.
std::optional<double> excess_sigma(const ParameterSet& set, std::initializer_list<Sensitivity> sensitivities) {
  double variance = 0.0;
  for (const Sensitivity& s : sensitivities) {
    const std::optional<double> sigma = set.uncertainty(s.member);
    if (!sigma) return std::nullopt;
    variance += (s.derivative * *sigma) * (s.derivative * *sigma);
  }
  return std::sqrt(variance);
}

std::string field_list(std::initializer_list<double P::*> members) {
  std::string list;
  for (double P::*member : members) {
    if (!list.empty()) list += ", ";
    list += field_of(member).name;
  }
  return list;
}

// A frame's tensor [[xx, 0, xz], [0, yy, 0], [xz, 0, zz]] (3.1). Its principal moments sum to
// its trace, so the excess is e = 2 lambda_max - (xx + yy + zz), lambda_max the largest moment:
// - lambda_max = yy: e = yy - xx - zz, gradient (de/dxx, de/dyy, de/dzz, de/dxz) = (-1, 1, -1, 0);
// - lambda_max = m + r, the xz block's mean m = (xx + zz)/2 plus its radius
//   r = sqrt(((xx - zz)/2)^2 + xz^2): e = 2 r - yy, and with dr/dxx = (xx - zz)/(4 r) =
//   -dr/dzz, dr/dxz = xz/r the gradient is ((xx - zz)/(2 r), -1, -(xx - zz)/(2 r), 2 xz/r).
//   r > 0 there: e > 0 and yy >= 0 give 2 r > 0.
void add_frame(const ParameterSet& set, std::string body, double P::*xx, double P::*yy, double P::*zz, double P::*xz,
               std::vector<InertiaViolation>& violations) {
  const P& p = set.values;
  const detail::PrincipalMoments moments = detail::principal_moments(p.*xx, p.*yy, p.*zz, p.*xz);
  if (!moments.breaks_triangle()) return;
  const std::array<double, 3>& m = moments.sorted;
  const double excess = m[2] - m[0] - m[1];
  const double mean = 0.5 * (p.*xx + p.*zz);
  const double radius = std::hypot(0.5 * (p.*xx - p.*zz), p.*xz);
  const std::optional<double> sigma = p.*yy >= mean + radius
                                          ? excess_sigma(set, {{xx, -1.0}, {yy, 1.0}, {zz, -1.0}, {xz, 0.0}})
                                          : excess_sigma(set, {{xx, (p.*xx - p.*zz) / (2.0 * radius)},
                                                               {yy, -1.0},
                                                               {zz, -(p.*xx - p.*zz) / (2.0 * radius)},
                                                               {xz, 2.0 * p.*xz / radius}});
  violations.push_back({std::move(body), field_list({xx, yy, zz, xz}), m, excess, sigma});
}

// A wheel's tensor diag(Ixx, Iyy, Ixx) (A 6): e = Iyy - 2 Ixx, gradient (de/dIxx, de/dIyy) =
// (-2, 1).
void add_wheel(const ParameterSet& set, std::string body, double P::*Ixx, double P::*Iyy,
               std::vector<InertiaViolation>& violations) {
  const double diametral = set.values.*Ixx, axial = set.values.*Iyy;
  if (!detail::wheel_breaks_triangle(diametral, axial)) return;
  violations.push_back({std::move(body),
                        field_list({Ixx, Iyy}),
                        {diametral, diametral, axial},
                        axial - 2.0 * diametral,
                        excess_sigma(set, {{Ixx, -2.0}, {Iyy, 1.0}})});
}

// printf-style formatting of one number for the message.
std::string formatted(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string InertiaViolation::message(std::string_view source) const {
  // Five significant digits for the moments, two (trailing zeros kept: "0.030") for the excess,
  // which is a measurement's error of a few standard deviations.
  std::string out =
      concat({source, ": ", body, " (", fields, "): principal moments ", formatted("%.5g", principal_moments[0]), ", ",
              formatted("%.5g", principal_moments[1]), ", ", formatted("%.5g", principal_moments[2]),
              " break the triangle inequality by ", formatted("%#.2g", excess), " kg m^2"});
  if (!sigma)
    out += " (no uncertainties known)";
  else if (*sigma > 0.0)
    out += concat({" (", formatted("%.1f", excess / *sigma), " standard deviations of the uncertainties)"});
  else
    out += " (the uncertainties are 0)";
  return out;
}

std::vector<InertiaViolation> inertia_violations(const ParameterSet& set) {
  std::vector<InertiaViolation> violations;
  add_wheel(set, "rear wheel R", &P::IRxx, &P::IRyy, violations);
  add_wheel(set, "front wheel F", &P::IFxx, &P::IFyy, violations);
  add_frame(set, "rear frame B", &P::IBxx, &P::IByy, &P::IBzz, &P::IBxz, violations);
  add_frame(set, "front frame H", &P::IHxx, &P::IHyy, &P::IHzz, &P::IHxz, violations);
  return violations;
}

std::vector<std::string> waived_inertia_warnings(const ParameterSet& set, std::string_view source,
                                                 std::string_view waiver) {
  std::vector<std::string> warnings;
  for (const InertiaViolation& violation : inertia_violations(set))
    warnings.push_back(concat({violation.message(source), "; accepted by ", waiver}));
  return warnings;
}

}  // namespace whipple
