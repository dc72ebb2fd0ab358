// Plain-text output of the `whipple` command, for people (JSON and CSV are for programs).
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace whipple::app {

/// The critical speeds' names and what happens at each, in the order v_d, v_w, v_c, for the
/// text of `whipple speeds` with or without uncertainties.
inline constexpr const char* kCriticalSpeedNames[3] = {"v_d", "v_w", "v_c"};
inline constexpr const char* kCriticalSpeedMeanings[3] = {
    "(two real roots merge into the weave)", "(the weave turns stable: Hopf)", "(the capsize root crosses 0)"};

/// 15 significant digits: the paper prints 14 decimals, and 15 digits of a double are exact.
std::string text_number(double x);

/// "4.293 +/- 0.071": `sigma` to two significant digits and `value` to the same decimal
/// place (GUM 7.2.6); "x +/- 0" with x to 15 digits for a zero sigma, "x +/- inf" for an
/// infinite one ("nan" for an undefined one).
std::string uncertain_text(double value, double sigma);

/// The decimals uncertain_text gives a finite, positive `sigma`: two significant digits
/// after rounding (negative for sigma >= 100: rounded to tens, hundreds, ...), at most 15.
int uncertainty_decimals(double sigma);

/// `x` with `decimals` digits after the point; for decimals < 0, rounded to 10^-decimals.
std::string fixed_number(double x, int decimals);

/// "name =\n  a  b\n  c  d\n" with aligned columns.
std::string text_matrix(std::string_view name, const Eigen::MatrixXd& matrix);

}  // namespace whipple::app
