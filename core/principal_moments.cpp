#include "principal_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace whipple::detail {

PrincipalMoments principal_moments(double xx, double yy, double zz, double xz) {
  // The xz block's eigenvalues are its mean +- radius; yy is the third moment.
  const double mean = 0.5 * (xx + zz);
  const double radius = std::hypot(0.5 * (xx - zz), xz);
  PrincipalMoments moments{{mean - radius, yy, mean + radius}, 0.0};
  std::sort(moments.sorted.begin(), moments.sorted.end());
  // The moments carry a few roundings (a sum, a halving, hypot, a sum) of the tensor's
  // largest entry, so a tensor exactly on a boundary (a planar body, a rod, a point mass:
  // zero tensor) may come out a few ulps over it. Allow 8 ulps of the tensor's scale; a
  // genuinely impossible tensor is off by far more.
  const double scale = std::max({std::abs(xx), std::abs(yy), std::abs(zz), std::abs(xz)});
  moments.tolerance = 8.0 * std::numeric_limits<double>::epsilon() * scale;
  return moments;
}

}  // namespace whipple::detail
