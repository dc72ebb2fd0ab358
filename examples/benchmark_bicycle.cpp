// The benchmark bicycle of Meijaard et al. (2007) through whipple's installed package: its
// critical speeds from the linearized model (Table 2(a)), and a short run of the nonlinear
// model from the section 8 start. Exit status 0 only if both agree with the paper.
#include <whipple/core/builtin_bicycles.hpp>
#include <whipple/linear/critical_speeds.hpp>
#include <whipple/linear/linear_model.hpp>
#include <whipple/simulation/simulation.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const whipple::BicycleParameters bicycle = whipple::benchmark_bicycle().values;

  const whipple::CriticalSpeeds speeds = whipple::critical_speeds(whipple::linear_model(bicycle), bicycle.g);
  std::printf("weave speed   v_w = %.14f m/s\n", *speeds.v_w);
  std::printf("capsize speed v_c = %.14f m/s\n", *speeds.v_c);

  whipple::SimulationOptions run;  // the section 8 start: upright at 4.6 m/s, lean rate 0.5 rad/s
  run.bicycle = bicycle;
  run.duration = 1.0;
  const whipple::SimulationResult result = whipple::simulate(run);
  const whipple::SimulationSummary& s = result.summary;
  std::printf("1 s of the nonlinear model: %s after %ld steps, energy drift %.1e\n", whipple::to_string(s.status),
              s.steps, s.energy.max_relative_drift);

  // Table 2(a) prints v_w and v_c to 14 decimals (data/reference/benchmark_table2a.json);
  // 1e-11 m/s leaves room for the last printed digit's rounding and the root solve. The run
  // is conservative: its energy holds to the integrator's tolerance.
  const bool linear_ok =
      std::abs(*speeds.v_w - 4.29238253634111) < 1e-11 && std::abs(*speeds.v_c - 6.02426201538837) < 1e-11;
  const bool nonlinear_ok = s.status == whipple::SimulationStatus::completed && s.energy.max_relative_drift < 1e-8;
  return linear_ok && nonlinear_ok ? 0 : 1;
}
