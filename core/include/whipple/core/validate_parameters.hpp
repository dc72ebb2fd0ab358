// Physical validity of a parameter set: every set that enters whipple, from any source,
// passes through validate() before anything computes with it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/core/parameters.hpp"

namespace whipple {

/// What validate() may waive.
struct ValidationOptions {
  /// Waives the triangle inequality of principal moments (a body's largest <= the sum of the
  /// other two; a wheel's Iyy <= 2 Ixx) for measured bicycles whose measured inertias break it
  /// (data/bicycles/README.md: Browser, Yellow). Every other rule stays, in particular
  /// principal moments >= 0: each tensor stays positive semidefinite.
  bool accept_measured_inertia = false;
};

/// Checks that `p` describes a physically possible Whipple bicycle: every value finite;
/// masses and radii not negative; the inertia tensors of B, H and both wheels (a wheel's
/// is diag(Ixx, Iyy, Ixx), (A 6)) with non-negative principal moments none of which exceeds
/// the sum of the other two (caption of Table 1; waived by options.accept_measured_inertia);
/// a wheel's Iyy <= 2 Ixx (the same inequality, waived with it); lambda in (-pi/2, pi/2);
/// w > 0; some mass; g >= 0; a wheel of zero radius with Iyy = 0.
/// @param source names the origin of `p` in the error message (a path, "benchmark", ...)
/// @throws ParameterError naming the source, the field and the rule broken
void validate(const BicycleParameters& p, std::string_view source, const ValidationOptions& options = {});

/// validate(set.values, source, options), and every known standard uncertainty finite and >= 0.
/// @throws ParameterError naming the source, the field and the rule broken
void validate(const ParameterSet& set, std::string_view source, const ValidationOptions& options = {});

/// `error` with "; <option> loads a measured bicycle that breaks it, with a warning" appended to
/// its detail if accept_measured_inertia waives its rule (inertia_triangle,
/// wheel_axial_inertia), else `error` itself: the refusal naming the way out, `option` as the
/// caller spells the waiver ("--accept-measured-inertia").
ParameterError with_measured_inertia_hint(const ParameterError& error, std::string_view option);

/// A body whose principal moments break the triangle inequality: what
/// ValidationOptions::accept_measured_inertia lets through, to be reported as a warning.
struct InertiaViolation {
  std::string body;    ///< "rear wheel R", "rear frame B", "front frame H" or "front wheel F"
  std::string fields;  ///< its fields as in parameter files: "IBxx, IByy, IBzz, IBxz", "IRxx, IRyy"
  std::array<double, 3> principal_moments;  ///< ascending [kg m^2]
  double excess;                            ///< the largest moment minus the sum of the other two, > 0 [kg m^2]
  /// The first-order standard deviation of `excess` from the standard uncertainties of the
  /// body's entries, taken as independent [kg m^2]; std::nullopt unless all are known.
  std::optional<double> sigma;

  /// "<source>: rear frame B (IBxx, IByy, IBzz, IBxz): principal moments 0.48066, 0.80576,
  /// 1.3164 break the triangle inequality by 0.030 kg m^2 (5.2 standard deviations of the
  /// uncertainties)", one line; "(no uncertainties known)" or "(the uncertainties are 0)"
  /// where sigma is unknown or 0.
  std::string message(std::string_view source) const;
};

/// The bodies of `set` (wheels R and F, frames B and H, in that order) whose principal moments
/// break the triangle inequality beyond the rounding validate() allows: those validate()
/// refuses for ParameterRule::inertia_triangle or wheel_axial_inertia, empty for any set that
/// passes it without options.
std::vector<InertiaViolation> inertia_violations(const ParameterSet& set);

/// The warning for each of inertia_violations(set), one line each: "<message(source)>;
/// accepted by <waiver>", `waiver` as the caller spells accept_measured_inertia.
std::vector<std::string> waived_inertia_warnings(const ParameterSet& set, std::string_view source,
                                                 std::string_view waiver);

}  // namespace whipple
