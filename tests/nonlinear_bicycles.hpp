// Shared by the nonlinear model's tests: the bicycles the nonlinear model is checked on and
// the states it is evaluated at.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "whipple/common/installation.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/nonlinear/eom.hpp"

namespace whipple::test {

/// The benchmark, the simplified benchmark and every measured bicycle in data/bicycles, loaded
/// with accept_measured_inertia (Browser and Yellow need it, see data/bicycles/README.md), that
/// has wheels (the two-mass skate's zero radii are a bad-input test of their own).
inline std::vector<ParameterSet> nonlinear_bicycles() {
  std::vector<ParameterSet> bicycles = {benchmark_bicycle(), simplified_benchmark_bicycle()};
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(whipple::data_directory() / "bicycles")) {
    const std::filesystem::path& path = entry.path();
    if (path.extension() == ".txt" && path.stem().string().rfind("LICENSE", 0) != 0) {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  for (const std::filesystem::path& path : files) {
    ParameterSet bicycle = load_bicycle(path.string(), {.accept_measured_inertia = true});
    if (bicycle.values.rR > 0.0 && bicycle.values.rF > 0.0) bicycles.push_back(std::move(bicycle));
  }
  return bicycles;
}

/// The benchmark bicycle's model (Table 1), built once.
inline const WhippleModel& benchmark_model() {
  static const WhippleModel model(benchmark_bicycle().values);
  return model;
}

/// The free coordinates with only lean and steer set (the others do not change the
/// dynamics: the ground is flat and level, the wheels axisymmetric).
inline EomCoordinates<double> lean_steer(double phi, double delta) {
  EomCoordinates<double> coordinates = EomCoordinates<double>::Zero();
  coordinates[kEomPhi] = phi;
  coordinates[kEomDelta] = delta;
  return coordinates;
}

/// The three independent speeds with forward speed v (v = -rR dtheta_R/dt, section 3(b)).
inline EomSpeeds<double> speeds(const BicycleParameters& p, double phi_dot, double delta_dot, double v) {
  return EomSpeeds<double>(phi_dot, delta_dot, -v / p.rR);
}

}  // namespace whipple::test
