#include "text_format.hpp"

#include <algorithm>
#include <cmath>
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

int uncertainty_decimals(double sigma) {
  int decimals = 1 - static_cast<int>(std::floor(std::log10(sigma)));
  // Rounding may carry sigma into the next decade (0.0996 -> 0.100): one decimal fewer then.
  if (std::round(sigma * std::pow(10.0, decimals)) >= 100.0) --decimals;
  return std::min(decimals, 15);  // below 1e-14 the value's own digits run out
}

std::string fixed_number(double x, int decimals) {
  char buffer[400];  // %f of the largest double has 309 digits
  if (decimals >= 0) {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, x);
  } else {  // to the 10^-decimals place: 1343704 -> 1300000
    const double unit = std::pow(10.0, -decimals);
    std::snprintf(buffer, sizeof buffer, "%.0f", std::round(x / unit) * unit);
  }
  return buffer;
}

std::string uncertain_text(double value, double sigma) {
  if (sigma == 0.0) return text_number(value) + " +/- 0";
  if (!std::isfinite(sigma)) return text_number(value) + (std::isnan(sigma) ? " +/- nan" : " +/- inf");
  const int decimals = uncertainty_decimals(sigma);
  return fixed_number(value, decimals) + " +/- " + fixed_number(sigma, decimals);
}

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
