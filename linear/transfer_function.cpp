#include "whipple/linear/transfer_function.hpp"

#include <cmath>
#include <numbers>

#include "whipple/common/check.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/linear/characteristic_polynomial.hpp"
#include "whipple/linear/eigen_analysis.hpp"

namespace whipple {
namespace {

constexpr std::string_view kInputNames[] = {"T_phi", "T_delta"};
constexpr std::string_view kOutputNames[] = {"phi", "delta", "phi_dot", "delta_dot"};

}  // namespace

std::string_view to_string(TorqueInput input) { return kInputNames[static_cast<int>(input)]; }
std::string_view to_string(ResponseOutput output) { return kOutputNames[static_cast<int>(output)]; }

std::optional<TorqueInput> torque_input_from(std::string_view text) {
  for (int k = 0; k < 2; ++k)
    if (text == kInputNames[k]) return static_cast<TorqueInput>(k);
  return std::nullopt;
}

std::optional<ResponseOutput> response_output_from(std::string_view text) {
  for (int k = 0; k < 4; ++k)
    if (text == kOutputNames[k]) return static_cast<ResponseOutput>(k);
  return std::nullopt;
}

TransferFunction transfer_function(const LinearModel& model, double v, double g, TorqueInput input,
                                   ResponseOutput output) {
  const int j = input == TorqueInput::T_phi ? 0 : 1;
  const int i = (output == ResponseOutput::phi || output == ResponseOutput::phi_dot) ? 0 : 1;
  // Cramer's rule on the 2x2 P(s) = s^2 M + s v C1 + K of (5.3): q_i = adj P(i, j) f_j / det P
  // with adj P = [P11, -P01; -P10, P00], each entry a quadratic in s.
  const bool diagonal = i == j;
  const int r = diagonal ? 1 - i : i;
  const int c = diagonal ? 1 - j : j;
  const double sign = diagonal ? 1.0 : -1.0;
  const Eigen::Matrix2d K = g * model.K0 + v * v * model.K2;  // (5.3)
  TransferFunction h;
  h.numerator = {sign * model.M(r, c), sign * v * model.C1(r, c), sign * K(r, c)};
  if (output == ResponseOutput::phi_dot || output == ResponseOutput::delta_dot) h.numerator.push_back(0.0);  // s q
  const QuarticCoefficients a = CharacteristicPolynomial(model, g).coefficients(v);  // (6.5), a[k] of s^k
  h.denominator = {a[4], a[3], a[2], a[1], a[0]};
  return h;
}

std::complex<double> evaluate_polynomial(std::span<const double> p, std::complex<double> s) {
  std::complex<double> sum = 0.0;
  for (double coefficient : p) sum = sum * s + coefficient;
  return sum;
}

std::vector<std::complex<double>> polynomial_roots(std::span<const double> p) {
  while (!p.empty() && p.front() == 0.0) p = p.subspan(1);
  std::vector<std::complex<double>> roots;
  while (p.size() > 1 && p.back() == 0.0) {
    roots.emplace_back(0.0, 0.0);
    p = p.subspan(0, p.size() - 1);
  }
  WHIPPLE_THROW_UNLESS(p.size() <= 3, "polynomial_roots: degree " + std::to_string(p.size() - 1) +
                                          " after the roots at 0 are divided out; at most 2 is solved");
  if (p.size() == 2) roots.emplace_back(-p[1] / p[0], 0.0);
  if (p.size() == 3) {
    const double a = p[0], b = p[1], c = p[2];
    const double discriminant = b * b - 4.0 * a * c;
    if (discriminant >= 0.0) {
      // q = -(b + sign(b) sqrt(D)) / 2 has no cancellation; the roots are q / a and c / q
      // (q != 0: c != 0 here, so b = 0 and D = 0 cannot both hold).
      const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
      roots.emplace_back(q / a, 0.0);
      roots.emplace_back(c / q, 0.0);
    } else {
      const double re = -b / (2.0 * a);
      const double im = std::abs(std::sqrt(-discriminant) / (2.0 * a));
      roots.emplace_back(re, im);
      roots.emplace_back(re, -im);
    }
  }
  return roots;
}

std::vector<std::complex<double>> transfer_zeros(const TransferFunction& h) { return polynomial_roots(h.numerator); }

std::vector<std::complex<double>> transfer_poles(const LinearModel& model, double v, double g) {
  const EigenAnalysis analysis = eigen_analysis(model, v, g);
  std::vector<std::complex<double>> poles;
  for (const Eigenpair& pair : analysis.pairs) poles.push_back(pair.value);
  return poles;
}

FrequencyResponse frequency_response(const TransferFunction& h, std::span<const double> frequencies) {
  FrequencyResponse response;
  for (double omega : frequencies) {
    const std::complex<double> s(0.0, omega);
    const std::complex<double> H = evaluate_polynomial(h.numerator, s) / evaluate_polynomial(h.denominator, s);
    response.magnitude_db.push_back(20.0 * std::log10(std::abs(H)));
    double phase = std::arg(H) * (180.0 / std::numbers::pi);
    if (!response.phase_deg.empty()) {
      const double previous = response.phase_deg.back();
      phase -= 360.0 * std::round((phase - previous) / 360.0);
    }
    response.phase_deg.push_back(phase);
  }
  return response;
}

std::vector<double> log_spaced(double a, double b, std::size_t n) {
  std::vector<double> omega(n);
  const double ratio = std::log(b / a);
  for (std::size_t k = 0; k < n; ++k)
    omega[k] = a * std::exp(ratio * static_cast<double>(k) / static_cast<double>(n - 1));
  omega.front() = a;
  omega.back() = b;
  return omega;
}

std::vector<double> default_bode_frequencies() { return log_spaced(0.1, 100.0, 200); }

void check_frequencies(std::span<const double> frequencies, std::string_view what) {
  for (std::size_t k = 0; k < frequencies.size(); ++k) {
    const double omega = frequencies[k];
    if (!(std::isfinite(omega) && omega > 0.0))
      throw InputError(concat(
          {what, ": frequency ", std::to_string(k), " = ", format_exact(omega), " rad/s is not positive and finite"}));
    if (k > 0 && !(omega > frequencies[k - 1]))
      throw InputError(concat({what, ": frequency ", std::to_string(k), " = ", format_exact(omega),
                               " rad/s is not above the one before: the frequencies must increase"}));
  }
}

BodeAnalysis bode_analysis(const LinearModel& model, double v, double g, TorqueInput input, ResponseOutput output,
                           std::span<const double> frequencies) {
  BodeAnalysis analysis{v, transfer_function(model, v, g, input, output), {}, transfer_poles(model, v, g), {}};
  analysis.zeros = transfer_zeros(analysis.h);
  analysis.response = frequency_response(analysis.h, frequencies);
  return analysis;
}

}  // namespace whipple
