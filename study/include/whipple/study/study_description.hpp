// A study: which bicycles, which starts (a grid or a seeded random sample), how each run is
// integrated and judged, and optionally the boundary search. Read from a JSON file (comments
// allowed) or built from command-line options; written back as canonical JSON, which the
// database keeps and every hash covers. The format: docs/studies.md, "The description".
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/common/error.hpp"
#include "whipple/core/parameter_set.hpp"
#include "whipple/simulation/simulation_options.hpp"
#include "whipple/study/fate.hpp"
#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// A description that breaks a rule; the message names the source, the field (as a JSON
/// path, for example "grid.speed") and the rule.
class StudyDescriptionError : public InputError {
 public:
  using InputError::InputError;
};

/// One axis of a grid: the values of one start quantity, in the order given.
struct GridAxis {
  StartQuantity quantity = StartQuantity::speed;
  std::vector<double> values;
};

/// One range of a random sample: the quantity is drawn uniformly from [min, max].
struct SampleRange {
  StartQuantity quantity = StartQuantity::speed;
  double min{}, max{};
};

/// A seeded random sample: run k's start is drawn from std::mt19937_64 seeded through a
/// std::seed_seq of the 32-bit halves of seed and k (so it does not depend on the other
/// runs), the ranges in the order given.
struct RandomSample {
  unsigned long seed = 1;
  long count = 0;
  std::vector<SampleRange> ranges;
};

/// The boundary search: at each speed, the pushes of `push` (from the study's start) that
/// recover: the pushes 0, max / scan, ..., max scanned, then every change between recovered
/// and not bisected down to `tolerance`.
struct BoundarySearch {
  StartQuantity push = StartQuantity::lean_rate;
  std::vector<double> speeds;  ///< [m/s]
  double max = 4.0;            ///< the largest push tried [unit of push]
  double tolerance = 1e-3;     ///< the bracket's width at the end [unit of push]
  long scan = 40;              ///< intervals of the scan of [0, max]
};

/// A study. Its runs: every bicycle (slowest) times every start of the grid (the axes in
/// the order given, the last fastest) or of the random sample.
struct StudyDescription {
  std::vector<ParameterSet> bicycles;  ///< each with its name; names unique
  /// Lets through bicycles whose principal moments break the triangle inequality, as
  /// --accept-measured-inertia does for the other commands (ValidationOptions): measured
  /// bicycles such as Browser and Yellow break it within their uncertainties
  /// (data/bicycles/README.md).
  bool accept_measured_inertia = false;
  /// The start every run begins from before the grid's or sample's values replace the
  /// quantities they vary (speed, lean, steer, lean_rate, steer_rate, yaw).
  InitialConditions start{.v = 4.6};
  std::vector<GridAxis> grid;          ///< the grid's axes (none with a random sample)
  std::optional<RandomSample> random;  ///< the random sample (instead of a grid)
  std::optional<BoundarySearch> boundary;
  /// Each run goes on until its outcome is decided, up to this long [s].
  double max_duration = 60.0;
  double output_step = 0.01;  ///< between the samples the outcome rules read [s]
  double fall_limit = 1.2;    ///< |phi| that ends a run "fell" [rad]
  /// Studies integrate with the explicit path by default: several times faster than IDA
  /// at the accuracy the outcome rules need (README, work-precision table).
  Integrator integrator = Integrator::erk;
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 1000000;
  FateRules rules;  ///< the constants of the outcome rules (fate.hpp)

  /// Starts of the grid or sample for each bicycle (0 with neither: a boundary-only study).
  long starts_per_bicycle() const;
  /// Runs of the grid or sample: bicycles times starts_per_bicycle().
  long run_count() const;
  /// (bicycle, speed) pairs of the boundary search (0 without one).
  long boundary_count() const;
};

/// The options every run of `description` shares (the maximum duration, output step, fall
/// limit, integrator, tolerances, step limit); the bicycle, the start and the fate watch
/// that stops the run are each run's own.
SimulationOptions shared_simulation_options(const StudyDescription& description);

/// Reads a description from JSON text (comments allowed). Bicycle file paths are relative
/// to `base_dir` (the folder of the description file). `source` names the text in errors.
/// @throws StudyDescriptionError naming the field and the rule; ParameterError from a
///   bicycle file. A refusal for the triangle inequality names the waiver.
StudyDescription parse_study_description(std::string_view text, const std::string& source,
                                         const std::filesystem::path& base_dir);

/// Reads the description file `path`. @throws StudyDescriptionError if it cannot be read,
///   and as parse_study_description.
StudyDescription read_study_description(const std::filesystem::path& path);

/// Checks the rules a description must keep whatever its source (parse_study_description
/// calls it): 1 to 10,000 valid bicycles (the triangle inequality of their principal moments
/// waived by accept_measured_inertia), their names unique, non-empty, one line of UTF-8; a
/// grid or a sample, not both, or only a boundary; every axis or range of a distinct quantity
/// with finite values (speeds of either sign, |lean| below fall_limit), none empty, min <= max;
/// count >= 1; at most 100,000,000 runs and as many boundary searches; the start finite and
/// the simulation options valid (SimulationOptions::validate); the outcome rules' safety >= 1,
/// weave_tolerance in (0, 0.1], steady_rate > 0, steady_hold > 0; boundary:
/// push one of lean, steer, lean_rate, steer_rate, speeds non-empty, max > 0 (below
/// fall_limit when the push is lean), tolerance in [1e-12 max, max), scan 1 to 10,000.
/// @throws StudyDescriptionError naming `source` and the field.
void validate(const StudyDescription& description, const std::string& source);

/// One line for each body of the description's bicycles whose principal moments break the
/// triangle inequality, as accept_measured_inertia lets through: "<bicycle>: <body>
/// (<fields>): principal moments ... break the triangle inequality by ...; accepted by
/// <waiver>" (InertiaViolation::message), `waiver` as the caller spells it. Empty without
/// such a body.
std::vector<std::string> waived_inertia_warnings(const StudyDescription& description, std::string_view waiver);

/// The canonical JSON of a valid description: one line, every field present (but
/// accept_measured_inertia, written only when true, so that the text of a study without the
/// waiver does not depend on it), the bicycles
/// written out with every parameter under "bicycles" ("vary" already expanded), each number
/// in the shortest form that reads back exactly. What the database stores and the hashes
/// cover; parse_study_description of it gives the same description, and the same text.
std::string canonical_json(const StudyDescription& description);

/// A commented description showing every field with its default (`whipple study --example`).
std::string example_description();

}  // namespace whipple::study
