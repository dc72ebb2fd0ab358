#include "whipple/study/study_runs.hpp"

#include <cmath>
#include <cstdint>
#include <random>

#include "whipple/common/cpu_time.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/version.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/simulation/simulation.hpp"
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

/// The judged run from `start`, stopped once its fate is decided, with its simulation; a start
/// the model cannot hold (the options are valid) is "refused" with the reason, and no samples.
ShownRun judged_simulation(const StudyDescription& description, const RunStart& start, double max_duration) {
  ShownRun shown;
  try {
    SimulationOptions options = simulation_options(description, start);
    options.duration = max_duration;
    // The outcome rules read the accelerations and energy, the records the residuals too.
    options.sample_content = SampleContent::accelerations;
    FateWatch watch(options.bicycle, description.rules);
    options.stop_when = [&watch](const TrajectorySample& s) { return watch.observe(s); };
    shown.simulation = simulate(options);
    shown.record = judge_run(shown.simulation, watch);
  } catch (const InputError& refused) {
    shown.record = RunRecord{};
    shown.record.outcome = Outcome::refused;
    shown.record.message = refused.what();
  }
  return shown;
}

RunRecord judged_run(const StudyDescription& description, const RunStart& start, double max_duration) {
  return judged_simulation(description, start, max_duration).record;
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
  for (double x : {description.max_duration, description.output_step, description.fall_limit, description.rtol,
                   description.atol, static_cast<double>(description.max_steps)})
    add(x);
  text += ' ';
  text += to_string(description.integrator);
  const FateRules& rules = description.rules;
  for (double x : {rules.safety, rules.weave_tolerance, rules.steady_rate, rules.steady_hold}) add(x);
  return text_hash(text + ' ' + what);
}

ShownRun simulate_run_shown(const StudyDescription& description, long run) {
  const RunStart start = run_start(description, run);
  ShownRun shown = judged_simulation(description, start, description.max_duration);
  RunRecord& record = shown.record;
  record.run = run;
  record.hash = run_hash(description, start);
  record.bicycle = description.bicycles[start.bicycle].name;
  record.start = start.initial;
  return shown;
}

RunRecord simulate_run(const StudyDescription& description, long run) {
  return simulate_run_shown(description, run).record;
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
                      format_exact(search.tolerance) + ' ' + std::to_string(search.scan));
}

namespace {

/// Where the linear model is compared with the runs (linear_push): the first 5 s, about
/// three weave cycles, within 10 % of the linear lean.
constexpr double kLinearHorizon = 5.0;
constexpr double kLinearFraction = 0.1;

/// The edges of the recovering pushes at one maximum duration, and whether any run was
/// undecided (only then can a longer run change them).
struct Edges {
  std::vector<BoundaryEdge> edges;
  Outcome at_zero = Outcome::failed;  ///< the outcome without a push
  bool undecided = false;
  long runs = 0;
};

Edges find_edges(const StudyDescription& description, const RunStart& start, double max_duration) {
  const BoundarySearch& search = *description.boundary;
  Edges found;
  auto outcome_at = [&](double push) {
    RunStart pushed = start;
    value_of(pushed.initial, search.push) = push;
    ++found.runs;
    const Outcome outcome = judged_run(description, pushed, max_duration).outcome;
    if (outcome == Outcome::undecided) found.undecided = true;
    return outcome;
  };
  const auto scan = static_cast<double>(search.scan);
  double low = 0.0;
  Outcome at_low = found.at_zero = outcome_at(low);
  for (long i = 1; i <= search.scan; ++i) {
    const double high = i == search.scan ? search.max : search.max * (static_cast<double>(i) / scan);
    const Outcome at_high = outcome_at(high);
    if ((at_low == Outcome::recovered) != (at_high == Outcome::recovered)) {
      BoundaryEdge edge{low, high, at_low, at_high};
      // Bisection keeps the two sides apart until they are closer than the tolerance (or
      // adjacent doubles).
      for (double middle = 0.5 * (edge.low + edge.high);
           edge.high - edge.low > search.tolerance && middle != edge.low && middle != edge.high;
           middle = 0.5 * (edge.low + edge.high)) {
        const Outcome at_middle = outcome_at(middle);
        if ((at_middle == Outcome::recovered) == (edge.at_low == Outcome::recovered)) {
          edge.low = middle;
          edge.at_low = at_middle;
        } else {
          edge.high = middle;
          edge.at_high = at_middle;
        }
      }
      found.edges.push_back(edge);
    }
    low = high;
    at_low = at_high;
  }
  return found;
}

/// The largest |phi| difference between the run from `start` and the linear model (5.3) at
/// its speed from the same lateral state, over the first kLinearHorizon seconds (or to the
/// run's fall), relative to the linear model's largest |phi| there.
double linear_error(const StudyDescription& description, const RunStart& start) {
  SimulationOptions options = simulation_options(description, start);
  options.duration = kLinearHorizon;
  options.sample_content = SampleContent::state;  // the lean alone is compared
  const SimulationResult run = simulate(options);
  const BicycleParameters& p = options.bicycle;
  const auto modes = eigen_decomposition_4x4(state_matrix(linear_model(p), start.initial.v, p.g));
  if (!modes) return INFINITY;
  const InitialConditions& i = start.initial;
  const Eigen::Vector4cd z0 = modes->V_inverse * Eigen::Vector4cd(i.phi, i.delta, i.phi_dot, i.delta_dot);
  double difference = 0.0, largest = 0.0;
  for (const TrajectorySample& s : run.trajectory) {
    const Eigen::Vector4cd z = ((modes->lambda * s.t).array().exp() * z0.array()).matrix();
    const double phi_linear = (modes->V.row(0) * z).value().real();
    difference = std::max(difference, std::abs(s.q[kPhi] - phi_linear));
    largest = std::max(largest, std::abs(phi_linear));
  }
  return largest > 0.0 ? difference / largest : INFINITY;
}

/// The largest push for which linear_error stays within kLinearFraction, by bisection on
/// [0, max] to the search's tolerance (the error grows with the push); nullopt when even the
/// smallest push tried exceeds it.
std::optional<double> linear_push(const StudyDescription& description, const RunStart& start, long& runs) {
  const BoundarySearch& search = *description.boundary;
  auto within = [&](double push) {
    RunStart pushed = start;
    value_of(pushed.initial, search.push) = push;
    ++runs;
    try {
      return linear_error(description, pushed) <= kLinearFraction;
    } catch (const InputError&) {
      return false;  // a start the model cannot hold
    }
  };
  if (within(search.max)) return search.max;
  double low = 0.0, high = search.max;
  for (double middle = 0.5 * (low + high); high - low > search.tolerance && middle != low && middle != high;
       middle = 0.5 * (low + high))
    (within(middle) ? low : high) = middle;
  if (low == 0.0) return std::nullopt;
  return low;
}

bool same_edges(const std::vector<BoundaryEdge>& a, const std::vector<BoundaryEdge>& b, double tolerance) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // Two brackets of width <= tolerance around the same change overlap or nearly touch.
    if (std::abs(a[i].low - b[i].low) > tolerance || std::abs(a[i].high - b[i].high) > tolerance) return false;
    if ((a[i].at_low == Outcome::recovered) != (b[i].at_low == Outcome::recovered)) return false;
  }
  return true;
}

}  // namespace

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
  const Edges found = find_edges(description, start, description.max_duration);
  record.edges = found.edges;
  record.runs = found.runs;
  record.converged = !found.undecided;
  if (found.undecided) {  // a longer run may decide what this one did not: look at twice the length
    const Edges longer = find_edges(description, start, 2.0 * description.max_duration);
    record.runs += longer.runs;
    record.converged = same_edges(found.edges, longer.edges, search.tolerance);
  }
  record.linear_push = linear_push(description, start, record.runs);
  // The largest recovering push: the top edge's recovering side, or the maximum itself.
  const bool zero_recovers = found.at_zero == Outcome::recovered;
  if (found.edges.empty()) {
    if (zero_recovers) {
      record.recovers = search.max;
    } else {  // not even the start without a push
      record.does_not_recover = 0.0;
      record.outcome_above = found.at_zero;
    }
  } else if (const BoundaryEdge& top = found.edges.back(); top.at_high == Outcome::recovered) {
    record.recovers = search.max;
  } else {
    record.recovers = top.low;
    record.does_not_recover = top.high;
    record.outcome_above = top.at_high;
  }
  record.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return record;
}

}  // namespace whipple::study
