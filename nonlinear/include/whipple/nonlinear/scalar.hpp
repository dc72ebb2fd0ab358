// The value part of a scalar that is either double or a forward-mode ceres::Jet, so that
// templated code can branch, iterate in double and check finiteness on the value alone.
#pragma once

#include <ceres/jet.h>

namespace whipple {

inline double value_of(double x) { return x; }

template <class S, int N>
double value_of(const ceres::Jet<S, N>& x) {
  return value_of(x.a);
}

}  // namespace whipple
