#include "whipple/study/study_runs.hpp"

#include <cmath>
#include <cstdint>
#include <random>

#include "whipple/common/cpu_time.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/version.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/nonlinear/simulation.hpp"
#include "whipple/study/outcome.hpp"

namespace whipple::study {
namespace {

/// The grid point `point`: mixed-radix digits, the last axis fastest.
void place_on_grid(const std::vector<GridAxis>& grid, long point, InitialConditions& initial) {
  for (auto axis = grid.rbegin(); axis != grid.rend(); ++axis) {
    const long size = static_cast<long>(axis->values.size());
    value_of(initial, axis->quantity) = axis->values[static_cast<std::size_t>(point % size)];
    point /= size;
  }
}

/// Draw `point` of the sample from its own seed sequence, independent of every other draw.
void draw_sample(const RandomSample& sample, long point, InitialConditions& initial) {
  const auto seed = static_cast<std::uint64_t>(sample.seed);
  const auto k = static_cast<std::uint64_t>(point);
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32)};
  std::mt19937_64 random(sequence);
  for (const SampleRange& range : sample.ranges)
    value_of(initial, range.quantity) = std::uniform_real_distribution<double>(range.min, range.max)(random);
}

}  // namespace

std::string text_hash(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  static const char digits[] = "0123456789abcdef";
  std::string hex(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) hex[static_cast<std::size_t>(i)] = digits[hash & 0xf];
  return hex;
}

namespace {

/// The judged run from `start`; a start the model cannot hold (the options are valid) is
/// "refused" with the reason.
RunRecord judged_run(const StudyDescription& description, const RunStart& start) {
  try {
    return judge_run(simulate(simulation_options(description, start)), description.rules);
  } catch (const InputError& refused) {
    RunRecord record;
    record.outcome = Outcome::refused;
    record.message = refused.what();
    return record;
  }
}

}  // namespace

RunStart run_start(const StudyDescription& description, long run) {
  const long points = description.starts_per_bicycle();
  RunStart start{static_cast<std::size_t>(run / points), description.start};
  if (description.random) {
    draw_sample(*description.random, run % points, start.initial);
  } else {
    place_on_grid(description.grid, run % points, start.initial);
  }
  return start;
}

SimulationOptions simulation_options(const StudyDescription& description, const RunStart& start) {
  SimulationOptions options = shared_simulation_options(description);
  options.bicycle = description.bicycles[start.bicycle].values;
  options.initial = start.initial;
  return options;
}

std::string run_hash(const StudyDescription& description, const RunStart& start, const std::string& what) {
  std::string text = WHIPPLE_VERSION;
  auto add = [&text](double value) { text += ' ' + format_exact(value); };
  for (const ParameterField& field : kParameterFields) add(description.bicycles[start.bicycle].values.*field.member);
  for (StartQuantity quantity : kStartQuantities) add(value_of(start.initial, quantity));
  for (double x : {description.duration, description.output_step, description.fall_limit, description.rtol,
                   description.atol, static_cast<double>(description.max_steps)})
    add(x);
  text += ' ';
  text += to_string(description.integrator);
  const OutcomeRules& rules = description.rules;
  for (double x : {rules.lean, rules.steer, rules.lean_rate, rules.steer_rate, rules.hold}) add(x);
  return text_hash(text + ' ' + what);
}

RunRecord simulate_run(const StudyDescription& description, long run) {
  const RunStart start = run_start(description, run);
  RunRecord record = judged_run(description, start);
  record.run = run;
  record.hash = run_hash(description, start);
  record.bicycle = description.bicycles[start.bicycle].name;
  record.start = start.initial;
  return record;
}

namespace {

RunStart boundary_start(const StudyDescription& description, long task) {
  const auto speeds = static_cast<long>(description.boundary->speeds.size());
  RunStart start{static_cast<std::size_t>(task / speeds), description.start};
  start.initial.v = description.boundary->speeds[static_cast<std::size_t>(task % speeds)];
  return start;
}

}  // namespace

std::string boundary_hash(const StudyDescription& description, long task) {
  const BoundarySearch& search = *description.boundary;
  return run_hash(description, boundary_start(description, task),
                  std::string("boundary ") + to_string(search.push) + ' ' + format_exact(search.max) + ' ' +
                      format_exact(search.tolerance));
}

BoundaryRecord search_boundary(const StudyDescription& description, long task) {
  const BoundarySearch& search = *description.boundary;
  const RunStart start = boundary_start(description, task);
  BoundaryRecord record;
  record.task = task;
  record.hash = boundary_hash(description, task);
  record.bicycle = description.bicycles[start.bicycle].name;
  record.speed = start.initial.v;
  record.push = search.push;
  const double cpu_start = thread_cpu_seconds();
  Outcome outcome = Outcome::failed;
  auto recovers_at = [&](double push) {
    RunStart pushed = start;
    value_of(pushed.initial, search.push) = push;
    ++record.runs;
    outcome = judged_run(description, pushed).outcome;
    return outcome == Outcome::upright;
  };
  double low = 0.0, high = search.max;
  if (recovers_at(high)) {
    record.recovers = high;
  } else if (Outcome at_high = outcome; !recovers_at(low)) {
    record.does_not_recover = low;
    record.outcome_above = outcome;
  } else {
    Outcome above = at_high;
    for (double middle = 0.5 * (low + high); high - low > search.tolerance && middle != low && middle != high;
         middle = 0.5 * (low + high)) {  // the bracket cannot shrink below adjacent doubles
      if (recovers_at(middle)) {
        low = middle;
      } else {
        high = middle;
        above = outcome;
      }
    }
    record.recovers = low;
    record.does_not_recover = high;
    record.outcome_above = above;
  }
  record.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return record;
}

}  // namespace whipple::study
