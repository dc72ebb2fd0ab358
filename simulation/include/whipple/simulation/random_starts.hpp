// Seeded random starts over the admissible range of the simulator, for robustness tests,
// benchmarks and studies: the same seed gives the same starts on every run of a build.
#pragma once

#include <random>
#include <vector>

#include "whipple/simulation/initial_conditions.hpp"

namespace whipple {

/// Uniform ranges of the drawn initial conditions; the rest of the state is zero.
struct StartRanges {
  double v_min = 0.5, v_max = 10.0;  ///< forward speed [m/s]
  double phi_max = 0.6;              ///< |lean| [rad]
  double delta_max = 0.8;            ///< |steer| [rad]
  double phi_dot_max = 2.0;          ///< |lean rate| [rad/s]
  double delta_dot_max = 3.0;        ///< |steer rate| [rad/s]
};

/// `count` starts drawn with std::mt19937_64(seed), in the order lean, steer, lean rate,
/// steer rate, speed for each start.
inline std::vector<InitialConditions> random_starts(unsigned long seed, int count, const StartRanges& r = {}) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> v(r.v_min, r.v_max), phi(-r.phi_max, r.phi_max),
      delta(-r.delta_max, r.delta_max), phi_dot(-r.phi_dot_max, r.phi_dot_max),
      delta_dot(-r.delta_dot_max, r.delta_dot_max);
  std::vector<InitialConditions> starts;
  for (int k = 0; k < count; ++k) {
    InitialConditions i;
    i.phi = phi(random);
    i.delta = delta(random);
    i.phi_dot = phi_dot(random);
    i.delta_dot = delta_dot(random);
    i.v = v(random);
    starts.push_back(i);
  }
  return starts;
}

/// `count` starts drawn with std::mt19937_64(seed) to swing the steer through crosswise
/// (|delta| passing pi/2, where the split of the rates picked at the start turns singular,
/// speed_partition.hpp): slow (0.5-1 m/s), the steer 0-0.4 rad to one side and turning that
/// way at 5-30 rad/s, lean +-0.3 rad, lean rate +-0.3 rad/s. Drawn in the order side, steer,
/// steer rate, lean, lean rate, speed for each start. About a fifth the simulator refuses (a
/// wheel's normal force negative at t = 0); of the rest, some lift a wheel before crosswise
/// or pass it slower than 5 rad/s (tests/test_simulation_crosswise.cpp counts them).
inline std::vector<InitialConditions> crosswise_starts(unsigned long seed, int count) {
  std::mt19937_64 random(seed);
  std::bernoulli_distribution left(0.5);
  std::uniform_real_distribution<double> v(0.5, 1.0), delta(0.0, 0.4), delta_dot(5.0, 30.0), phi(-0.3, 0.3),
      phi_dot(-0.3, 0.3);
  std::vector<InitialConditions> starts;
  for (int k = 0; k < count; ++k) {
    const double side = left(random) ? 1.0 : -1.0;
    InitialConditions i;
    i.delta = side * delta(random);
    i.delta_dot = side * delta_dot(random);
    i.phi = phi(random);
    i.phi_dot = phi_dot(random);
    i.v = v(random);
    starts.push_back(i);
  }
  return starts;
}

}  // namespace whipple
