#include "whipple/core/validate_parameters.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"

namespace whipple {

namespace {

// The table entry named `name`, which the callers know exists.
const ParameterField& named(const std::string& name) {
  const ParameterField* field = find_field(name);
  assert(field != nullptr);
  return *field;
}

// "name = value" for messages.
std::string shown(std::string_view name, double value) {
  return std::string(name) + " = " + format_short(value);
}

void check_finite(const BicycleParameters& p, std::string_view source) {
  for (const ParameterField& field : kParameterFields)
    if (!std::isfinite(p.*field.member))
      throw ParameterError(std::string(source), std::string(field.name),
                           ParameterRule::not_finite, shown(field.name, p.*field.member));
}

void check_not_negative(const BicycleParameters& p, std::string_view source,
                        double BicycleParameters::*member, ParameterRule rule) {
  const ParameterField& field = field_of(member);
  if (p.*member < 0.0)
    throw ParameterError(std::string(source), std::string(field.name), rule,
                         shown(field.name, p.*member));
}

// A rigid body's inertia tensor [[Ixx, 0, Ixz], [0, Iyy, 0], [Ixz, 0, Izz]] (3.1): its
// principal moments are Iyy and the eigenvalues of the xz block, mean +- radius.
void check_tensor(const BicycleParameters& p, std::string_view source, char body) {
  const std::string I = std::string("I") + body;
  const auto entry = [&](const char* axes) { return p.*named(I + axes).member; };
  const double xx = entry("xx"), yy = entry("yy"), zz = entry("zz"), xz = entry("xz");
  const double mean = 0.5 * (xx + zz);
  const double radius = std::hypot(0.5 * (xx - zz), xz);
  std::array<double, 3> moments{mean + radius, yy, mean - radius};
  std::sort(moments.begin(), moments.end());

  // The moments carry a few roundings (a sum, a halving, hypot, a sum) of the tensor's
  // largest entry, so a tensor exactly on a boundary (a planar body, a rod, a point mass:
  // zero tensor) may come out a few ulps over it. Allow 8 ulps of the tensor's scale; a
  // genuinely impossible tensor is off by far more. Zero tensors get a zero tolerance and
  // pass exactly.
  const double scale = std::max({std::abs(xx), std::abs(yy), std::abs(zz), std::abs(xz)});
  const double tolerance = 8.0 * std::numeric_limits<double>::epsilon() * scale;
  const std::string fields = I + "xx, " + I + "yy, " + I + "zz, " + I + "xz";
  const std::string values = "principal moments " + format_short(moments[0]) + ", " +
                             format_short(moments[1]) + ", " + format_short(moments[2]);
  if (moments[0] < -tolerance)
    throw ParameterError(std::string(source), fields, ParameterRule::negative_inertia, values);
  if (moments[2] > moments[0] + moments[1] + tolerance)
    throw ParameterError(std::string(source), fields, ParameterRule::inertia_triangle,
                         values + ": " + format_short(moments[2]) + " > " +
                             format_short(moments[0]) + " + " + format_short(moments[1]));
}

// A wheel's tensor is diag(Ixx, Iyy, Ixx) (A 6): its principal moments are its entries, so
// the triangle inequality reduces to Iyy <= 2 Ixx (Ixx <= Ixx + Iyy is Iyy >= 0).
void check_wheel(const BicycleParameters& p, std::string_view source, char wheel) {
  const std::string I = std::string("I") + wheel;
  const ParameterField& radius = named(std::string("r") + wheel);
  const ParameterField& diametral = named(I + "xx");
  const ParameterField& axial = named(I + "yy");
  const double r = p.*radius.member, Ixx = p.*diametral.member, Iyy = p.*axial.member;
  for (const ParameterField* field : {&diametral, &axial})
    if (p.*field->member < 0.0)
      throw ParameterError(std::string(source), std::string(field->name),
                           ParameterRule::negative_inertia,
                           shown(field->name, p.*field->member));
  // Doubling is exact in binary floating point, so the planar wheel Iyy = 2 Ixx passes
  // exactly with no tolerance.
  if (Iyy > 2.0 * Ixx)
    throw ParameterError(std::string(source), std::string(axial.name),
                         ParameterRule::wheel_axial_inertia,
                         shown(axial.name, Iyy) + " > 2 " + std::string(diametral.name) +
                             " = " + format_short(2.0 * Ixx));
  // A zero-radius wheel (the two-mass skate, TmsBenchmark.txt: rR = rF = 0, IRyy = IFyy = 0)
  // is a legal linear model: it is a skate edge, with no spin angular momentum. Its
  // gyrostatic coefficient S = Iyy / r (A 18) is then defined as 0. With Iyy != 0, S would be
  // infinite: refuse. (The nonlinear model refuses zero radii itself.)
  if (r == 0.0 && Iyy != 0.0)
    throw ParameterError(std::string(source), std::string(axial.name),
                         ParameterRule::zero_radius_spin,
                         shown(radius.name, r) + ", " + shown(axial.name, Iyy));
}

}  // namespace

void validate(const BicycleParameters& p, std::string_view source) {
  check_finite(p, source);
  if (p.w <= 0.0)
    throw ParameterError(std::string(source), "w", ParameterRule::wheel_base, shown("w", p.w));
  if (!(std::abs(p.lambda) < std::numbers::pi / 2))
    throw ParameterError(std::string(source), "lam", ParameterRule::steer_tilt_range,
                         shown("lam", p.lambda));
  check_not_negative(p, source, &BicycleParameters::g, ParameterRule::negative_gravity);
  for (auto mass : {&BicycleParameters::mR, &BicycleParameters::mB, &BicycleParameters::mH,
                    &BicycleParameters::mF})
    check_not_negative(p, source, mass, ParameterRule::negative_mass);
  if (p.mR + p.mB + p.mH + p.mF == 0.0)
    throw ParameterError(std::string(source), "mR, mB, mH, mF", ParameterRule::no_mass);
  for (auto radius : {&BicycleParameters::rR, &BicycleParameters::rF})
    check_not_negative(p, source, radius, ParameterRule::negative_radius);
  check_wheel(p, source, 'R');
  check_wheel(p, source, 'F');
  check_tensor(p, source, 'B');
  check_tensor(p, source, 'H');
}

void validate(const ParameterSet& set, std::string_view source) {
  validate(set.values, source);
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const std::optional<double>& sigma = set.uncertainties[i];
    if (!sigma) continue;
    const std::string name(kParameterFields[i].name);
    if (!std::isfinite(*sigma))
      throw ParameterError(std::string(source), name, ParameterRule::not_finite,
                           "uncertainty " + format_short(*sigma));
    if (*sigma < 0.0)
      throw ParameterError(std::string(source), name, ParameterRule::negative_uncertainty,
                           "uncertainty " + format_short(*sigma));
  }
}

}  // namespace whipple
