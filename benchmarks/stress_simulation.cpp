// Stress of both integrators over seeded random starts, 3 s each: 10,000 over the admissible
// range (README, "Robustness": speed 0.5-10 m/s, lean +-0.6 rad, steer +-0.8 rad, lean rate
// +-2 rad/s, steer rate +-3 rad/s) at the default tolerances, 1,000 each at (rtol, atol) =
// (1e-6, 1e-8) and (1e-12, 1e-14), and the 100 starts that swing the steer through crosswise
// (crosswise_starts) at all three. Per set: the outcomes of each integrator, the failed runs
// (each as a command line), IDA's restarts and the explicit path's repeats by IDA (the runs'
// notes), the runs whose two integrators end by different events, and the largest difference
// of the two event times with its start. Not a Google Benchmark: a count, run by hand
// (docs/nonlinear-model.md has its figures); `stress_simulation 0.1` runs a tenth of each set.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/simulation/initial_conditions.hpp"
#include "whipple/simulation/random_starts.hpp"
#include "whipple/simulation/simulation.hpp"

namespace {

using namespace whipple;

std::string command_line(const InitialConditions& i, double rtol, double atol, Integrator integrator) {
  char text[400];
  std::snprintf(text, sizeof text,
                "whipple simulate --speed %.17g --lean %.17g --steer %.17g --lean-rate %.17g --steer-rate %.17g "
                "--duration 3 --rtol %g --atol %g --integrator %s",
                i.v, i.phi, i.delta, i.phi_dot, i.delta_dot, rtol, atol, to_string(integrator));
  return text;
}

struct Counts {
  long refused = 0, completed = 0, fell = 0, failed = 0, noted = 0;
};

void count(const SimulationSummary& s, Counts& counts) {
  if (s.status == SimulationStatus::completed) ++counts.completed;
  if (s.status == SimulationStatus::fell) ++counts.fell;
  if (s.status == SimulationStatus::failed) ++counts.failed;
  if (!s.note.empty()) ++counts.noted;
}

void run_set(const char* name, const std::vector<InitialConditions>& starts, double rtol, double atol) {
  Counts ida_counts, erk_counts;
  long different_events = 0;
  double worst = 0.0;
  std::string worst_start;
  std::vector<std::string> problems;
  double cpu = 0.0;
  for (const InitialConditions& start : starts) {
    SimulationResult by[2];
    try {
      for (int k = 0; k < 2; ++k) {
        SimulationOptions options;
        options.initial = start;
        options.duration = 3.0;
        options.rtol = rtol;
        options.atol = atol;
        options.integrator = k == 0 ? Integrator::ida : Integrator::erk;
        by[k] = simulate(options);
        cpu += by[k].summary.cpu_seconds;
      }
    } catch (const InitialConditionError&) {  // no pitch, or a wheel leaving the ground at t = 0
      ++ida_counts.refused, ++erk_counts.refused;
      continue;
    } catch (const NoConfigurationError&) {
      ++ida_counts.refused, ++erk_counts.refused;
      continue;
    }
    const SimulationSummary &ida = by[0].summary, &erk = by[1].summary;
    count(ida, ida_counts);
    count(erk, erk_counts);
    for (const SimulationSummary* s : {&ida, &erk}) {
      const Integrator integrator = s == &ida ? Integrator::ida : Integrator::erk;
      if (s->status == SimulationStatus::failed)
        problems.push_back("failed: " + command_line(start, rtol, atol, integrator) + ": " + s->message);
      if (!s->note.empty()) problems.push_back("note: " + command_line(start, rtol, atol, integrator) + ": " + s->note);
    }
    if (ida.status != erk.status || ida.fall_event != erk.fall_event) {
      ++different_events;
      problems.push_back("different events: " + command_line(start, rtol, atol, Integrator::ida) + ": ida " +
                         ida.message + "; erk " + erk.message);
      continue;
    }
    const double difference = std::abs(ida.t_end - erk.t_end);
    if (difference > worst) worst = difference, worst_start = command_line(start, rtol, atol, Integrator::ida);
  }
  std::printf(
      "%s, rtol %g atol %g: %zu starts, %ld refused; ida %ld completed, %ld fell, %ld failed, %ld noted; "
      "erk %ld completed, %ld fell, %ld failed, %ld noted; %ld with different events; largest event time "
      "difference %.2e s (%s); %.1f s of CPU\n",
      name, rtol, atol, starts.size(), ida_counts.refused, ida_counts.completed, ida_counts.fell, ida_counts.failed,
      ida_counts.noted, erk_counts.completed, erk_counts.fell, erk_counts.failed, erk_counts.noted, different_events,
      worst, worst_start.empty() ? "none" : worst_start.c_str(), cpu);
  for (const std::string& problem : problems) std::printf("  %s\n", problem.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  if (!(scale > 0.0 && scale <= 1.0)) {
    std::fprintf(stderr, "stress_simulation: the scale must be in (0, 1], not %s\n", argv[1]);
    return 2;
  }
  const auto scaled = [&](int count) { return std::max(1, static_cast<int>(std::lround(scale * count))); };
  run_set("random", random_starts(20261225, scaled(10000)), 1e-10, 1e-12);
  run_set("random", random_starts(20261226, scaled(1000)), 1e-6, 1e-8);
  run_set("random", random_starts(20261227, scaled(1000)), 1e-12, 1e-14);
  const std::vector<InitialConditions> crosswise = crosswise_starts(20261224, scaled(100));
  run_set("crosswise", crosswise, 1e-10, 1e-12);
  run_set("crosswise", crosswise, 1e-6, 1e-8);
  run_set("crosswise", crosswise, 1e-12, 1e-14);
  return 0;
}
