// The rules every study description keeps, whatever its source (validate), and what the
// description counts (its runs and boundary speeds, without overflow).
#include "whipple/study/study_description.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "description_text.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/printable_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/validate_parameters.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/model_errors.hpp"

namespace whipple::study {

using namespace detail;

namespace {

// ---------------------------------------------------------------------------------------
// Counting, without overflow

long saturated(std::size_t n) {
  return n > static_cast<std::size_t>(std::numeric_limits<long>::max()) ? std::numeric_limits<long>::max()
                                                                        : static_cast<long>(n);
}

/// a * b for a, b >= 0, held at the largest long where it would overflow.
long saturating_product(long a, long b) {
  if (a == 0 || b == 0) return 0;
  if (a > std::numeric_limits<long>::max() / b) return std::numeric_limits<long>::max();
  return a * b;
}

// ---------------------------------------------------------------------------------------
// Validation

struct Checker {
  const StudyDescription& d;
  const std::string& source;

  void require(bool rule_holds, std::string_view field, std::string_view rule) const {
    if (!rule_holds) fail(source, field, rule);
  }
  void require_finite(double value, std::string_view field) const {
    require(std::isfinite(value), field, "not a finite number");
  }
  void require_positive(double value, std::string_view field) const {
    require_finite(value, field);
    require(value > 0.0, field, concat({"must be positive, not ", format_short(value)}));
  }
  void require_inside_fall_limit(double lean, std::string_view field) const {
    require(std::abs(lean) < d.fall_limit, field,
            concat({"|lean| must be below fall_limit = ", format_short(d.fall_limit), ", not ", format_short(lean)}));
  }

  void bicycles() const {
    require(!d.bicycles.empty(), "bicycle", "needs at least one bicycle");
    require(d.bicycles.size() <= kMaxBicycles, "bicycle", "more than 10,000 bicycles");
    for (std::size_t i = 0; i < d.bicycles.size(); ++i) bicycle(i);
  }

  void bicycle(std::size_t i) const {
    const std::string field = element_path("bicycle", i);
    const std::string& name = d.bicycles[i].name;
    require(!name.empty(), member_path(field, "name"), "must not be empty");
    // Names head every report and enter the canonical JSON: one line of UTF-8.
    require(printable(name) == name, member_path(field, "name"), "must be UTF-8 text without control characters");
    for (std::size_t j = 0; j < i; ++j)
      require(d.bicycles[j].name != name, member_path(field, "name"),
              concat({"'", name, "' is already the name of ", element_path("bicycle", j)}));
    try {
      whipple::validate(d.bicycles[i], concat({source, ": ", field}), bicycle_validation(d));
    } catch (const ParameterError& error) {
      throw StudyDescriptionError(with_waiver_hint(error).what());
    }
    try {  // a bicycle the linear model takes but the nonlinear one cannot (zero-radius wheels)
      const WhippleModel model(d.bicycles[i].values);
    } catch (const NonlinearModelError& error) {
      detail::fail(source, field, concat({"'", name, "' cannot be simulated: ", error.what()}));
    }
  }

  /// The options as SimulationOptions::validate sees them; its message names its field as
  /// the description does ("simulation option rtol = ...: must lie in ...").
  void simulation() const {
    for (auto [key, value] :
         {std::pair{"max_duration", d.max_duration}, std::pair{"output_step", d.output_step},
          std::pair{"fall_limit", d.fall_limit}, std::pair{"rtol", d.rtol}, std::pair{"atol", d.atol}})
      require_finite(value, key);
    for (StartQuantity quantity : kStartQuantities)
      require_finite(value_of(d.start, quantity), member_path("start", to_string(quantity)));
    SimulationOptions options = shared_simulation_options(d);
    options.initial = d.start;
    try {
      options.validate();
    } catch (const InputError& error) {
      option_failed(error.what());
    }
  }

  [[noreturn]] void option_failed(const std::string& message) const {
    constexpr std::string_view prefix = "simulation option ";
    const std::size_t equals = message.find(" = ");
    const std::size_t colon = equals == std::string::npos ? equals : message.find(": ", equals);
    if (!message.starts_with(prefix) || colon == std::string::npos) fail(source, "simulation options", message);
    std::string field = message.substr(prefix.size(), equals - prefix.size());
    if (field == "initial lean phi") field = "start.lean";
    if (field == "duration") field = "max_duration";  // each run's, which the description bounds
    fail(source, field, std::string_view(message).substr(colon + 2));
  }

  void starts() const {
    require(d.grid.empty() || !d.random, "random", "a study has a grid or a random sample, not both");
    std::vector<StartQuantity> seen;
    for (const GridAxis& axis : d.grid) grid_axis(axis, seen);
    if (d.random) random(*d.random);
  }

  void distinct(StartQuantity quantity, std::vector<StartQuantity>& seen, std::string_view field) const {
    require(std::find(seen.begin(), seen.end(), quantity) == seen.end(), field, "repeats a quantity");
    seen.push_back(quantity);
  }

  void grid_axis(const GridAxis& axis, std::vector<StartQuantity>& seen) const {
    const std::string field = member_path("grid", to_string(axis.quantity));
    distinct(axis.quantity, seen, field);
    require(!axis.values.empty(), field, "has no values");
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      require_finite(axis.values[i], element_path(field, i));
      if (axis.quantity == StartQuantity::lean) require_inside_fall_limit(axis.values[i], element_path(field, i));
    }
  }

  void random(const RandomSample& sample) const {
    require(sample.count >= 1, "random.count", concat({"must be at least 1, not ", std::to_string(sample.count)}));
    require(!sample.ranges.empty(), "random.ranges", "has no quantities");
    std::vector<StartQuantity> seen;
    for (const SampleRange& range : sample.ranges) {
      const std::string field = member_path("random.ranges", to_string(range.quantity));
      distinct(range.quantity, seen, field);
      require_finite(range.min, element_path(field, 0));
      require_finite(range.max, element_path(field, 1));
      require(range.min <= range.max, field, "min must not exceed max");
      // std::uniform_real_distribution needs max - min to be a double.
      require(std::isfinite(range.max - range.min), field, "is wider than the range of a double");
      if (range.quantity == StartQuantity::lean) {
        require_inside_fall_limit(range.min, element_path(field, 0));
        require_inside_fall_limit(range.max, element_path(field, 1));
      }
    }
  }

  void counts() const {
    const std::string_view field = d.random ? "random.count" : "grid";
    require(d.run_count() <= kMaxRuns, field, "gives more than 100,000,000 runs (bicycles times starts)");
    require(d.boundary_count() <= kMaxRuns, "boundary.speeds",
            "gives more than 100,000,000 searches (bicycles times speeds)");
  }

  void outcome() const {
    const FateRules& rules = d.rules;
    require_finite(rules.safety, "outcome.safety");
    require(rules.safety >= 1.0, "outcome.safety", concat({"must be at least 1, not ", format_short(rules.safety)}));
    require_finite(rules.weave_tolerance, "outcome.weave_tolerance");
    require(rules.weave_tolerance > 0.0 && rules.weave_tolerance <= 0.1, "outcome.weave_tolerance",
            concat({"must be in (0, 0.1], not ", format_short(rules.weave_tolerance)}));
    require_positive(rules.steady_rate, "outcome.steady_rate");
    require_positive(rules.steady_hold, "outcome.steady_hold");
  }

  void boundary() const {
    if (!d.boundary) return;
    const BoundarySearch& search = *d.boundary;
    require(std::find(kPushes.begin(), kPushes.end(), search.push) != kPushes.end(), "boundary.push",
            concat({"must be one of ", quantity_names(kPushes), ", not ", to_string(search.push)}));
    require(!search.speeds.empty(), "boundary.speeds", "has no values");
    for (std::size_t i = 0; i < search.speeds.size(); ++i)
      require_finite(search.speeds[i], element_path("boundary.speeds", i));
    require_positive(search.max, "boundary.max");
    // The push replaces the start's lean: every push tried must start inside the fall limit.
    if (search.push == StartQuantity::lean) require_inside_fall_limit(search.max, "boundary.max");
    require_finite(search.tolerance, "boundary.tolerance");
    // Below a millionth of a millionth of max, bisection would meet the spacing of doubles.
    require(search.tolerance >= 1e-12 * search.max && search.tolerance < search.max, "boundary.tolerance",
            concat({"must be in [1e-12 max, max) with max = ", format_short(search.max), ", not ",
                    format_short(search.tolerance)}));
    require(search.scan >= 1 && search.scan <= 10000, "boundary.scan",
            concat({"must be 1 to 10,000, not ", std::to_string(search.scan)}));
  }
};

}  // namespace

SimulationOptions shared_simulation_options(const StudyDescription& description) {
  SimulationOptions options;
  options.duration = description.max_duration;
  options.output_step = description.output_step;
  options.fall_limit = description.fall_limit;
  options.integrator = description.integrator;
  options.rtol = description.rtol;
  options.atol = description.atol;
  options.max_steps = description.max_steps;
  return options;
}

long StudyDescription::starts_per_bicycle() const {
  if (random) return std::max(random->count, 0L);
  if (grid.empty()) return 0;
  long starts = 1;
  for (const GridAxis& axis : grid) starts = saturating_product(starts, saturated(axis.values.size()));
  return starts;
}

long StudyDescription::run_count() const {
  return saturating_product(saturated(bicycles.size()), starts_per_bicycle());
}

long StudyDescription::boundary_count() const {
  if (!boundary) return 0;
  return saturating_product(saturated(bicycles.size()), saturated(boundary->speeds.size()));
}

std::vector<std::string> waived_inertia_warnings(const StudyDescription& description, std::string_view waiver) {
  std::vector<std::string> warnings;
  for (const ParameterSet& bicycle : description.bicycles)
    for (std::string& warning : whipple::waived_inertia_warnings(bicycle, bicycle.name, waiver))
      warnings.push_back(std::move(warning));
  return warnings;
}

void validate(const StudyDescription& description, const std::string& source) {
  const Checker checker{description, source};
  checker.bicycles();
  checker.simulation();
  checker.starts();
  checker.outcome();
  checker.boundary();
  checker.counts();
}
}  // namespace whipple::study
