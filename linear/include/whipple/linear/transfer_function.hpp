// The transfer functions of the linearized equations (5.3) of Meijaard et al. (2007) in the
// Laplace domain, P(s) q = f with P(s) = s^2 M + s v C1 + g K0 + v^2 K2: from one applied
// torque (T_phi or T_delta) to one of phi, delta, phi', delta', as a ratio of polynomials in
// s (by Cramer's rule, q = adj P(s) f / det P(s)), and their frequency response.
#pragma once

#include <complex>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "whipple/linear/linear_model.hpp"

namespace whipple {

/// The torque of (5.3) the transfer function starts from: f = (T_phi, T_delta).
enum class TorqueInput { T_phi, T_delta };

/// The response the transfer function ends at: a coordinate q = (phi, delta) or its rate.
enum class ResponseOutput { phi, delta, phi_dot, delta_dot };

std::string_view to_string(TorqueInput input);
std::string_view to_string(ResponseOutput output);
/// "T_phi", "T_delta"; nullopt for any other text.
std::optional<TorqueInput> torque_input_from(std::string_view text);
/// "phi", "delta", "phi_dot", "delta_dot"; nullopt for any other text.
std::optional<ResponseOutput> response_output_from(std::string_view text);

/// H(s) = numerator(s) / denominator(s), each a polynomial in s with its coefficients from
/// the highest power down (the order numpy.polyval and scipy.signal take).
struct TransferFunction {
  std::vector<double> numerator;    ///< adj P(s)(output, input), times s for a rate: degree 2 or 3
  std::vector<double> denominator;  ///< det P(s), (6.5): det M s^4 + ... , degree 4
};

/// The transfer function from `input` to `output` at speed v [m/s] and gravity g [N/kg].
TransferFunction transfer_function(const LinearModel& model, double v, double g, TorqueInput input,
                                   ResponseOutput output);

/// p(s) by Horner's rule, p's coefficients from the highest power down.
std::complex<double> evaluate_polynomial(std::span<const double> p, std::complex<double> s);

/// The roots of a real polynomial of degree at most 2 after its roots at s = 0 are divided
/// out (every numerator of transfer_function is): those zeros first, then the quadratic's
/// by the cancellation-free formula, a complex pair with Im > 0 first. Leading coefficients
/// that are exactly 0 lower the degree. @throws ComputationError for a higher degree.
std::vector<std::complex<double>> polynomial_roots(std::span<const double> p);

/// The zeros of H: the roots of its numerator.
std::vector<std::complex<double>> transfer_zeros(const TransferFunction& h);

/// The poles of H: the roots of det P(s) (6.5), which are the eigenvalues of (5.3), in the
/// slot order of eigen_analysis (whipple/linear/eigen_analysis.hpp) at the same speed.
std::vector<std::complex<double>> transfer_poles(const LinearModel& model, double v, double g);

/// |H(i omega)| in dB (20 log10 |H|) and its phase arg H(i omega) in degrees, unwrapped: the
/// first in (-180, 180], each next one moved by a multiple of 360 to within 180 of the one
/// before (so the frequencies must be close enough for the phase to turn less than 180
/// degrees between neighbours).
struct FrequencyResponse {
  std::vector<double> magnitude_db;
  std::vector<double> phase_deg;
};

/// The response at each of `frequencies` omega [rad/s], in their order.
FrequencyResponse frequency_response(const TransferFunction& h, std::span<const double> frequencies);

/// n >= 2 frequencies log-spaced from a to b (both kept exactly), a * (b / a)^(k / (n - 1)).
std::vector<double> log_spaced(double a, double b, std::size_t n);

/// The frequencies `whipple bode` and whipple.bode take by default: log_spaced(0.1, 100, 200)
/// [rad/s], around the weave's 1 to 10 rad/s.
std::vector<double> default_bode_frequencies();

/// Frequencies for a Bode diagram: positive, finite and increasing.
/// @throws InputError naming `what` and the first that is not.
void check_frequencies(std::span<const double> frequencies, std::string_view what);

/// Everything `whipple bode` gives at one speed.
struct BodeAnalysis {
  double v{};                               ///< forward speed [m/s]
  TransferFunction h;                       ///< its polynomials
  std::vector<std::complex<double>> zeros;  ///< transfer_zeros
  std::vector<std::complex<double>> poles;  ///< transfer_poles
  FrequencyResponse response;               ///< at the frequencies given
};

/// The transfer function from `input` to `output` at speed v, its zeros, poles and response.
/// @throws ComputationError as eigen_analysis.
BodeAnalysis bode_analysis(const LinearModel& model, double v, double g, TorqueInput input, ResponseOutput output,
                           std::span<const double> frequencies);

}  // namespace whipple
