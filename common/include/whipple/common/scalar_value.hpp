// The value part of a scalar that templated numerical code is written for: a double itself,
// or the value of a forward-mode ceres::Jet (its member `a`, recursively for nested Jets),
// so that such code can branch, iterate in double, check finiteness and print on the value.
#pragma once

#include <type_traits>

namespace whipple {

template <class T>
double value_of(const T& x) {
  if constexpr (std::is_arithmetic_v<T>) {
    return static_cast<double>(x);
  } else {
    return value_of(x.a);
  }
}

}  // namespace whipple
