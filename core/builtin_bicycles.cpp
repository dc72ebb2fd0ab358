#include "whipple/core/builtin_bicycles.hpp"

#include <numbers>
#include <utility>

#include "whipple/core/validate_parameters.hpp"

namespace whipple {

namespace {

// Table 1 defines its values as exact, so every field's standard uncertainty is 0. Built-in
// sets pass through validate like any other.
ParameterSet exact(std::string name, const BicycleParameters& values) {
  ParameterSet set{std::move(name), values, {}};
  set.uncertainties.fill(0.0);
  validate(set, set.name);
  return set;
}

}  // namespace

ParameterSet benchmark_bicycle() {
  BicycleParameters p;  // Table 1
  p.w = 1.02;
  p.c = 0.08;
  p.lambda = std::numbers::pi / 10;
  p.g = 9.81;
  p.rR = 0.3;
  p.mR = 2.0;
  p.IRxx = 0.0603;
  p.IRyy = 0.12;
  p.xB = 0.3;
  p.zB = -0.9;
  p.mB = 85.0;
  p.IBxx = 9.2;
  p.IByy = 11.0;
  p.IBzz = 2.8;
  p.IBxz = 2.4;
  p.xH = 0.9;
  p.zH = -0.7;
  p.mH = 4.0;
  p.IHxx = 0.05892;
  p.IHyy = 0.06;
  p.IHzz = 0.00708;
  p.IHxz = -0.00756;
  p.rF = 0.35;
  p.mF = 3.0;
  p.IFxx = 0.1405;
  p.IFyy = 0.28;
  return exact("benchmark", p);
}

ParameterSet simplified_benchmark_bicycle() {
  BicycleParameters p = benchmark_bicycle().values;  // supplementary section 5
  // Both wheels planar (Iyy = 2 Ixx) and identical.
  p.rR = p.rF = 0.35;
  p.mR = p.mF = 3.0;
  p.IRxx = p.IFxx = 0.14;
  p.IRyy = p.IFyy = 0.28;
  // Rear frame: a point mass m_B at (x_B, z_B) as in Table 1, I_B = 0.
  p.IBxx = p.IByy = p.IBzz = p.IBxz = 0.0;
  // Front frame: neither mass nor inertia.
  p.mH = 0.0;
  p.IHxx = p.IHyy = p.IHzz = p.IHxz = 0.0;
  return exact("simplified", p);
}

}  // namespace whipple
