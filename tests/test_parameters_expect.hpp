// Shared by the parameter tests: expecting a ParameterError that names its source, field
// and rule, and random valid parameter sets for round trips.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <string_view>

#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameter_set.hpp"

namespace whipple::test {

/// Runs `action`, which must throw a ParameterError for `rule` about `field` from `source`
/// (on `line`, if given), whose message names all of them.
template <typename Action>
void expect_parameter_error(Action&& action, ParameterRule rule, std::string_view source, std::string_view field,
                            std::optional<std::size_t> line = std::nullopt) {
  try {
    action();
    ADD_FAILURE() << "no ParameterError; expected: " << describe(rule);
  } catch (const ParameterError& error) {
    const std::string message = error.what();
    EXPECT_EQ(error.rule(), rule) << message;
    EXPECT_EQ(error.source(), source) << message;
    EXPECT_EQ(error.field(), field) << message;
    EXPECT_EQ(error.line(), line) << message;
    std::string where(source);
    if (line) where += ":" + std::to_string(*line);
    EXPECT_EQ(message.rfind(where + ": ", 0), 0u) << message;  // starts with the source
    if (!field.empty()) {
      EXPECT_NE(message.find(std::string(field) + ": "), std::string::npos) << message;
    }
    EXPECT_NE(message.find(describe(rule)), std::string::npos) << message;
  }
}

/// A random physically valid parameter set: positive wheel base, tilt within (-pi/2, pi/2),
/// tensors built from random principal moments that satisfy the triangle inequality and a
/// random rotation about y, wheels with Iyy <= 2 Ixx; random uncertainties on about half
/// of the fields. Full 53-bit mantissas exercise the 17-digit round trip.
inline ParameterSet random_parameter_set(std::mt19937_64& random, std::string name) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto between = [&](double low, double high) { return low + (high - low) * unit(random); };
  BicycleParameters p;
  p.w = between(0.5, 1.5);
  p.c = between(-0.1, 0.2);
  p.lambda = between(-1.5, 1.5);
  p.g = between(0.0, 20.0);
  p.rR = between(0.1, 0.5);
  p.rF = between(0.1, 0.5);
  p.mR = between(0.0, 5.0);
  p.mF = between(0.0, 5.0);
  p.mB = between(1.0, 100.0);
  p.mH = between(0.0, 10.0);
  p.IRxx = between(0.01, 0.2);
  p.IRyy = 2.0 * p.IRxx * unit(random);
  p.IFxx = between(0.01, 0.2);
  p.IFyy = 2.0 * p.IFxx * unit(random);
  p.xB = between(0.0, 1.0);
  p.zB = between(-1.2, -0.2);
  p.xH = between(0.5, 1.2);
  p.zH = between(-1.0, -0.3);
  const auto tensor = [&](double& xx, double& yy, double& zz, double& xz) {
    // Principal moments a, b, c with c strictly inside [|a - b|, a + b], rotated about y.
    const double a = between(0.1, 10.0), b = between(0.1, 10.0);
    const double low = std::abs(a - b), high = a + b;
    const double c = low + (high - low) * between(0.01, 0.99);
    const double angle = between(-std::numbers::pi, std::numbers::pi);
    const double cos = std::cos(angle), sin = std::sin(angle);
    xx = a * cos * cos + c * sin * sin;
    zz = a * sin * sin + c * cos * cos;
    xz = (a - c) * sin * cos;
    yy = b;
  };
  tensor(p.IBxx, p.IByy, p.IBzz, p.IBxz);
  tensor(p.IHxx, p.IHyy, p.IHzz, p.IHxz);
  ParameterSet set{std::move(name), p, {}};
  for (std::optional<double>& sigma : set.uncertainties)
    if (unit(random) < 0.5) sigma = between(0.0, 0.01);
  return set;
}

}  // namespace whipple::test
