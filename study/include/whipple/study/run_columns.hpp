// The columns of a study's runs, one definition for `whipple study export` (runs_csv.hpp) and
// the Python module's read_study: the run's index and hash, the bicycle, the start, the
// outcome and its message, the end state, the times, the residuals and the cost.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// A cell: an integer (run, steps), a number (absent: nullopt; decided_time, fall_time), or text.
using RunCell = std::variant<long, std::optional<double>, std::string>;

struct RunColumn {
  std::string name;  ///< "run", "speed", "outcome", ...
  std::string unit;  ///< "m/s", "rad", ...; empty for a count, a ratio or text
  RunCell (*value)(const RunRecord&);

  /// "name [unit]", or the name alone without a unit.
  std::string header() const { return unit.empty() ? name : name + " [" + unit + "]"; }
};

/// Every column, in order.
const std::vector<RunColumn>& run_columns();

}  // namespace whipple::study
