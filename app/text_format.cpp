#include "app/text_format.hpp"

#include <cstdio>

#include "whipple/common/number_text.hpp"

namespace whipple::app {
namespace {

std::string printf_number(const char* format, double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

}  // namespace

std::string text_number(double x) { return printf_number("%.15g", x); }


std::string text_matrix(std::string_view name, const Eigen::MatrixXd& matrix) {
  std::string out = std::string(name) + " =\n";
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    out += " ";
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) out += printf_number(" %22.15g", matrix(i, j));
    out += "\n";
  }
  return out;
}

}  // namespace whipple::app
