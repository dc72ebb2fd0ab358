// `whipple study`: runs a nonlinear initial-condition study into its folder (the SQLite
// database, the figures), resumes one, exports its rows as CSV, runs one of its runs again
// (study_show.hpp), prints an example description. The work is whipple::study's; this file
// turns options into a description, reports, and registers the subcommand and its own
// subcommands on the command line.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

/// The command's options. Without a description file, the options describe a study on one
/// bicycle: each start quantity given as START:STOP:STEP or V1,V2,... is an axis of the grid
/// (in the order speed, lean, steer, lean_rate, steer_rate, yaw), as one number it is the
/// start's value.
struct StudyOptions {
  std::string description;  ///< the description file; empty: the options below
  std::string output;       ///< the study folder
  bool resume = false;      ///< continue the study in `output`
  int jobs = 0;             ///< worker threads, 0: one per core (one per rank under MPI)
  long chunk = 64;          ///< runs handed to an MPI rank at a time (study::MpiShare)
  int rank0_jobs = -1;      ///< rank 0's worker threads under MPI; -1: jobs below 16 ranks, 0 from 16 on
  bool plot = true;         ///< draw the figures at the end
  std::string python;       ///< the Python for the figures; empty: found at run time

  std::string bicycle{"benchmark"};
  bool accept_measured_inertia = false;                         ///< the description's "accept_measured_inertia"
  std::vector<std::pair<std::string, std::string>> quantities;  ///< (name, value text) given
  std::vector<std::pair<std::string, double>> numbers;          ///< (description field, value) given
  std::string integrator;                                       ///< empty: the studies' default
  std::string boundary;         ///< the pushed quantity of a boundary search; empty: none
  std::string boundary_speeds;  ///< its speeds, START:STOP:STEP or V1,V2,...
};

/// The command's output on stdout, its exit status (0, or kSimulationFailedStatus when a
/// run of the study ended "failed") and then the line for stderr that says how many failed
/// and why the first did (empty otherwise).
struct StudyResult {
  std::string output;
  int status = 0;
  std::string failure;
};

/// Runs (or resumes) the study; progress on stderr.
/// @throws UsageError for options that contradict each other; StudyDescriptionError,
///   StudyDatabaseError, ParameterError, OutputError as the library does.
StudyResult study_command(const StudyOptions& options);

/// `whipple study status DIR`: the rows done of the total, the outcomes so far and whether a
/// process is writing the study, or what --resume would run; readable while the study runs.
std::string study_status_command(const std::string& dir);

/// `whipple study export DIR --csv FILE [--where EXPR]`: the runs of the study in `dir` (those
/// for which the SQL expression `where` holds, if given) as CSV in `file`, streamed row by row
/// in constant memory through a temporary file and a rename; returns a one-line report.
std::string study_export_command(const std::string& dir, const std::string& file, const std::string& where = {});

/// `whipple study` registered on `app` with its subcommands `status`, `show` (study_show.hpp)
/// and `export`, their options read into a StudyOptions and the subcommands' arguments; the
/// callback of the one given (or --example) leaves its work in `chosen`.
void add_study_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
