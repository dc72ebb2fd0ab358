#include "whipple/core/validate_parameters.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

#include "principal_moments.hpp"
#include "whipple/common/concat.hpp"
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
std::string shown(std::string_view name, double value) { return std::string(name) + " = " + format_short(value); }

void check_finite(const BicycleParameters& p, std::string_view source) {
  for (const ParameterField& field : kParameterFields)
    if (!std::isfinite(p.*field.member))
      throw ParameterError(std::string(source), std::string(field.name), ParameterRule::not_finite,
                           shown(field.name, p.*field.member));
}

void check_not_negative(const BicycleParameters& p, std::string_view source, double BicycleParameters::*member,
                        ParameterRule rule) {
  const ParameterField& field = field_of(member);
  if (p.*member < 0.0)
    throw ParameterError(std::string(source), std::string(field.name), rule, shown(field.name, p.*member));
}

// A rigid body's inertia tensor [[Ixx, 0, Ixz], [0, Iyy, 0], [Ixz, 0, Izz]] (3.1): its
// principal moments must not be negative and, unless waived, must satisfy the triangle
// inequality.
void check_tensor(const BicycleParameters& p, std::string_view source, char body, const ValidationOptions& options) {
  const std::string I = std::string("I") + body;
  const auto entry = [&](const char* axes) { return p.*named(I + axes).member; };
  const detail::PrincipalMoments principal =
      detail::principal_moments(entry("xx"), entry("yy"), entry("zz"), entry("xz"));
  const std::array<double, 3>& moments = principal.sorted;
  const std::string fields = I + "xx, " + I + "yy, " + I + "zz, " + I + "xz";
  const std::string values = "principal moments " + format_short(moments[0]) + ", " + format_short(moments[1]) + ", " +
                             format_short(moments[2]);
  if (moments[0] < -principal.tolerance)
    throw ParameterError(std::string(source), fields, ParameterRule::negative_inertia, values);
  if (principal.breaks_triangle() && !options.accept_measured_inertia)
    throw ParameterError(
        std::string(source), fields, ParameterRule::inertia_triangle,
        values + ": " + format_short(moments[2]) + " > " + format_short(moments[0]) + " + " + format_short(moments[1]));
}

// A wheel's tensor is diag(Ixx, Iyy, Ixx) (A 6): its principal moments are its entries, so
// the triangle inequality reduces to Iyy <= 2 Ixx (principal_moments.hpp).
void check_wheel(const BicycleParameters& p, std::string_view source, char wheel, const ValidationOptions& options) {
  const std::string I = std::string("I") + wheel;
  const ParameterField& radius = named(std::string("r") + wheel);
  const ParameterField& diametral = named(I + "xx");
  const ParameterField& axial = named(I + "yy");
  const double r = p.*radius.member, Ixx = p.*diametral.member, Iyy = p.*axial.member;
  for (const ParameterField* field : {&diametral, &axial})
    if (p.*field->member < 0.0)
      throw ParameterError(std::string(source), std::string(field->name), ParameterRule::negative_inertia,
                           shown(field->name, p.*field->member));
  if (detail::wheel_breaks_triangle(Ixx, Iyy) && !options.accept_measured_inertia)
    throw ParameterError(
        std::string(source), std::string(axial.name), ParameterRule::wheel_axial_inertia,
        shown(axial.name, Iyy) + " > 2 " + std::string(diametral.name) + " = " + format_short(2.0 * Ixx));
  // A zero-radius wheel (the two-mass skate, TmsBenchmark.txt: rR = rF = 0, IRyy = IFyy = 0)
  // is a legal linear model: it is a skate edge, with no spin angular momentum. Its
  // gyrostatic coefficient S = Iyy / r (A 18) is then defined as 0. With Iyy != 0, S would be
  // infinite: refuse. (The nonlinear model refuses zero radii itself.)
  if (r == 0.0 && Iyy != 0.0)
    throw ParameterError(std::string(source), std::string(axial.name), ParameterRule::zero_radius_spin,
                         shown(radius.name, r) + ", " + shown(axial.name, Iyy));
}

}  // namespace

void validate(const BicycleParameters& p, std::string_view source, const ValidationOptions& options) {
  check_finite(p, source);
  if (p.w <= 0.0) throw ParameterError(std::string(source), "w", ParameterRule::wheel_base, shown("w", p.w));
  if (!(std::abs(p.lambda) < std::numbers::pi / 2))
    throw ParameterError(std::string(source), "lam", ParameterRule::steer_tilt_range, shown("lam", p.lambda));
  check_not_negative(p, source, &BicycleParameters::g, ParameterRule::negative_gravity);
  for (auto mass : {&BicycleParameters::mR, &BicycleParameters::mB, &BicycleParameters::mH, &BicycleParameters::mF})
    check_not_negative(p, source, mass, ParameterRule::negative_mass);
  if (p.mR + p.mB + p.mH + p.mF == 0.0)
    throw ParameterError(std::string(source), "mR, mB, mH, mF", ParameterRule::no_mass);
  for (auto radius : {&BicycleParameters::rR, &BicycleParameters::rF})
    check_not_negative(p, source, radius, ParameterRule::negative_radius);
  check_wheel(p, source, 'R', options);
  check_wheel(p, source, 'F', options);
  check_tensor(p, source, 'B', options);
  check_tensor(p, source, 'H', options);
}

ParameterError with_measured_inertia_hint(const ParameterError& error, std::string_view option) {
  if (error.rule() != ParameterRule::inertia_triangle && error.rule() != ParameterRule::wheel_axial_inertia)
    return error;
  return ParameterError(
      error.source(), error.field(), error.rule(),
      concat({error.detail(), "; ", option, " loads a measured bicycle that breaks it, with a warning"}), error.line());
}

void validate(const ParameterSet& set, std::string_view source, const ValidationOptions& options) {
  validate(set.values, source, options);
  for (std::size_t i = 0; i < kParameterCount; ++i) {
    const std::optional<double>& sigma = set.uncertainties[i];
    if (!sigma) continue;
    const std::string name(kParameterFields[i].name);
    if (!std::isfinite(*sigma))
      throw ParameterError(std::string(source), name, ParameterRule::not_finite, "uncertainty " + format_short(*sigma));
    if (*sigma < 0.0)
      throw ParameterError(std::string(source), name, ParameterRule::negative_uncertainty,
                           "uncertainty " + format_short(*sigma));
  }
}

}  // namespace whipple
