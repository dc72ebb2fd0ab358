#include "whipple/linear/mode_shape.hpp"

#include <cmath>
#include <numbers>

#include "whipple/common/check.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple {

std::array<ModeShape, 4> mode_shapes(const EigenAnalysis& analysis) {
  std::array<ModeShape, 4> shapes;
  for (std::size_t k = 0; k < 4; ++k) {
    const Eigenpair& pair = analysis.pairs[k];
    const std::complex<double> phi = pair.vector[0];  // x = (phi, delta, phi', delta')
    WHIPPLE_THROW_UNLESS(phi != 0.0, "mode_shapes: the " + std::string(to_string(pair.mode)) + " eigenvector at v = " +
                                         format_exact(analysis.v) + " m/s has no lean: it cannot be scaled to phi = 1");
    std::complex<double> steer = pair.vector[1] / phi;
    if (steer.imag() == 0.0) steer.imag(0.0);  // -0: a real ratio below 0 has phase 180, not -180
    shapes[k] = {pair.value, pair.mode, steer, std::abs(steer), std::arg(steer) * (180.0 / std::numbers::pi)};
  }
  return shapes;
}

}  // namespace whipple
