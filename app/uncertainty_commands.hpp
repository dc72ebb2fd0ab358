// `whipple speeds` and `whipple eigen` with --uncertainty (first order) or --samples N
// (Monte Carlo): the critical speeds and eigenvalues with their uncertainties from the
// parameters' standard uncertainties, and Figure 3 with uncertainty bands (--figure DIR).
#pragma once

#include <string>
#include <vector>

#include "linear_commands.hpp"
#include "uncertainty_options.hpp"
#include "whipple/core/parameter_set.hpp"

namespace whipple::app {

/// The critical speeds of `bicycle` with their uncertainties, as `format`; Monte Carlo draws
/// are validated as the bicycle was (`accept_measured_inertia`: ValidationOptions).
/// @throws InputError for Monte Carlo options out of range; ComputationError as
///   critical_speed_uncertainty or monte_carlo
std::string speeds_uncertainty_text(const ParameterSet& bicycle, const UncertaintyOptions& options, OutputFormat format,
                                    bool accept_measured_inertia);

/// The eigenvalues of `bicycle` at `speeds` with their uncertainties, as `format`; with
/// options.figure also Figure 3 with the bands (first order: value +- 2 sigma; Monte Carlo:
/// the 2.5 and 97.5 % quantiles) and the self-stable range with its uncertainty.
/// @throws as speeds_uncertainty_text; OutputError when the figure cannot be drawn
std::string eigen_uncertainty_text(const ParameterSet& bicycle, const std::vector<double>& speeds,
                                   const UncertaintyOptions& options, OutputFormat format,
                                   bool accept_measured_inertia);

}  // namespace whipple::app
