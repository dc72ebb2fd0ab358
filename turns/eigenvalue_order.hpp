// The order in which a turn's four eigenvalues are reported, shared by both held quantities.
#pragma once

#include <algorithm>
#include <array>
#include <complex>

namespace whipple {

/// By decreasing real part, a complex pair's positive imaginary part first.
inline void sort_eigenvalues(std::array<std::complex<double>, 4>& eigenvalues) {
  std::sort(eigenvalues.begin(), eigenvalues.end(), [](std::complex<double> a, std::complex<double> b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
}

/// Every one has a negative real part.
inline bool all_decay(const std::array<std::complex<double>, 4>& eigenvalues) {
  return std::all_of(eigenvalues.begin(), eigenvalues.end(),
                     [](std::complex<double> lambda) { return lambda.real() < 0.0; });
}

}  // namespace whipple
