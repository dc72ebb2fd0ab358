// Plain-text output of the `whipple` command, for people (JSON and CSV are for programs).
#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>

namespace whipple::app {

/// 15 significant digits: the paper prints 14 decimals, and 15 digits of a double are exact.
std::string text_number(double x);

/// "name =\n  a  b\n  c  d\n" with aligned columns.
std::string text_matrix(std::string_view name, const Eigen::MatrixXd& matrix);

}  // namespace whipple::app
