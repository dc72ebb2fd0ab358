// Speed of the nonlinear model's evaluations (nonlinear/): the Newton-Euler terms every DAE
// residual is built from (the residual itself is timed in bench_simulation), and the
// equations of motion at one state (the `whipple eom` command, and with Jets the
// linearization's work). The aim: a residual within 2 microseconds. The state is near
// the section 8 run's start (benchmark bicycle, v = 4.6 m/s, phi_dot = 0.5 rad/s), leaned and
// steered a little so that no term vanishes.
#include <benchmark/benchmark.h>

#include <ceres/jet.h>

#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/nonlinear/dynamics.hpp"
#include "whipple/nonlinear/eom.hpp"

namespace whipple {
namespace {

const WhippleModel kModel(benchmark_bicycle().values);

EomCoordinates<double> coordinates() {
  EomCoordinates<double> c = EomCoordinates<double>::Zero();
  c[kEomPhi] = 0.05;
  c[kEomDelta] = 0.02;
  return c;
}

EomSpeeds<double> speeds() { return {0.5, 0.1, -4.6 / kModel.geometry().rR}; }

const EquationsOfMotion<double> kEom = equations_of_motion(kModel, coordinates(), speeds());

// M, f, G and Phi alone (dynamics.hpp): the tree kinematics and the four bodies' sums.
void BM_DynamicsTerms(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(dynamics_terms(kModel, kEom.q, kEom.u, GeneralizedInputs<double>{}));
  }
}
BENCHMARK(BM_DynamicsTerms);

// The equations of motion at one state: the pitch solve, the dependent rates, the 13 x 13
// Newton-Euler solve and the contact forces (what `whipple eom` computes).
void BM_EquationsOfMotion(benchmark::State& state) {
  const EomCoordinates<double> c = coordinates();
  const EomSpeeds<double> s = speeds();
  for (auto _ : state) benchmark::DoNotOptimize(equations_of_motion(kModel, c, s));
}
BENCHMARK(BM_EquationsOfMotion);

// The same with exact first derivatives by all 12 variables of the full linearization
// (ceres::Jet, linearization.hpp): the 7 coordinates, the 3 speeds, T_phi and T_delta.
void BM_EquationsOfMotionJet12(benchmark::State& state) {
  using Jet = ceres::Jet<double, 12>;
  EomCoordinates<Jet> c;
  EomSpeeds<Jet> s;
  for (int k = 0; k < 7; ++k) c[k] = Jet(coordinates()[k], k);
  for (int k = 0; k < 3; ++k) s[k] = Jet(speeds()[k], 7 + k);
  const GeneralizedInputs<Jet> tau{Jet(0.0, 10), Jet(0.0, 11), Jet(0.0)};
  for (auto _ : state) benchmark::DoNotOptimize(equations_of_motion(kModel, c, s, tau));
}
BENCHMARK(BM_EquationsOfMotionJet12);

}  // namespace
}  // namespace whipple
