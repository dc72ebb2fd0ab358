#include "study_show.hpp"

#include <optional>

#include "animation_output.hpp"
#include "simulate_command.hpp"  // kSimulationFailedStatus
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/study/runs_csv.hpp"
#include "whipple/study/study_database.hpp"
#include "whipple/study/study_description.hpp"
#include "whipple/study/study_runs.hpp"

namespace whipple::app {

StudyResult study_show_command(const StudyShowOptions& options) {
  const study::StudyDatabase database = study::StudyDatabase::open(options.dir);
  const study::StudyIdentity& identity = database.identity();
  const std::string file = study::StudyDatabase::file_in(options.dir).string();
  const std::string run = std::to_string(options.run);
  const std::string option = concat({"study show --run ", run});
  if (options.run < 0 || options.run >= identity.run_count)
    throw UsageError(concat({option, ": not a run of the study in ", options.dir, " (its runs: 0 to ",
                             std::to_string(identity.run_count - 1), ")"}));
  std::optional<study::RunRecord> stored;
  database.for_each_run([&stored](const study::RunRecord& row) { stored = row; }, concat({"run = ", run}));
  if (!stored)
    throw UsageError(concat({option, ": ", file, " holds no row of run ", run, " yet (whipple study --resume --output ",
                             options.dir, " runs it)"}));

  // The description as the database holds it: canonical JSON, the bicycles written out whole.
  const study::StudyDescription description = study::parse_study_description(identity.description, file, options.dir);
  study::ShownRun shown = study::simulate_run_shown(description, options.run);
  shown.record.cpu_seconds = stored->cpu_seconds;
  // runs_csv_row writes each number with 17 significant digits, which tell every double from
  // every other (a NaN comes back from the database as a quiet NaN, written "nan"): the same
  // line is the same row, bit for bit.
  if (study::runs_csv_row(shown.record) != study::runs_csv_row(*stored))
    return {"", kSimulationFailedStatus,
            concat({option, ": the rerun's row differs from the row in ", file, " (written by whipple ",
                    identity.version, "): the run is not reproduced bit for bit, no page written"})};

  const study::RunRecord& record = shown.record;
  if (!options.animation.empty()) {
    if (record.outcome == study::Outcome::refused)
      throw UsageError(concat(
          {option, " --animation: the run's start was refused (", record.message, "): there are no samples to draw"}));
    write_command_animation(options.animation, description.bicycles[study::run_start(description, options.run).bicycle],
                            shown.simulation);
  }
  return {concat({"run ", run, " of ", options.dir, ": ", to_string(record.outcome), " (", record.message,
                  "), its row in the database reproduced bit for bit\n"}),
          0, ""};
}

}  // namespace whipple::app
