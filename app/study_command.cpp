#include "study_command.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli_options.hpp"
#include "progress_meter.hpp"
#include "simulate_command.hpp"  // kSimulationFailedStatus
#include "speed_list.hpp"
#include "study_show.hpp"
#include "usage_error.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/printable_text.hpp"
#include "whipple/study/runs_csv.hpp"
#include "whipple/study/study_database.hpp"
#include "whipple/study/study_description.hpp"
#include "whipple/study/study_figures.hpp"
#include "whipple/study/study_mpi.hpp"
#include "whipple/study/study_runner.hpp"
#include "whipple/study/study_status.hpp"

namespace whipple::app {
namespace {

using OrderedJson = nlohmann::ordered_json;

constexpr int kMaxJobs = 1024;         // worker threads: far beyond the cores of one machine
constexpr long kMaxChunk = 1'000'000;  // runs handed out at a time: a chunk's rows are one MPI message
// From this many ranks on, rank 0 computes no runs by default: its worker would add at most
// 1/16 of the study's pace while taking processor time from the thread that hands out the
// chunks and writes every rank's rows (docs/studies.md, "Parallel runs and resuming").
constexpr int kRanksWithoutRank0Jobs = 16;
using study::StudyDescription;

/// START:STOP:STEP as the description writes it, V1,V2,... as an array of numbers, one
/// number as itself.
OrderedJson values_json(const std::string& text, const std::string& option) {
  if (text.find(':') != std::string::npos) return text;
  const std::vector<double> values = parse_speed_list(text, option);
  return values.size() == 1 ? OrderedJson(values.front()) : OrderedJson(values);
}

/// The description the options give: a quantity with ':' or ',' is a grid axis, a number
/// the start's value; "boundary.x" numbers go into the boundary search.
OrderedJson description_from_options(const StudyOptions& options) {
  OrderedJson description = {{"bicycle", options.bicycle}};
  if (options.accept_measured_inertia) description["accept_measured_inertia"] = true;
  OrderedJson start = OrderedJson::object(), grid = OrderedJson::object();
  for (const auto& [name, text] : options.quantities) {
    std::string option = "--" + name;  // lean_rate: --lean-rate
    std::replace(option.begin(), option.end(), '_', '-');
    // Several values are an axis of the grid, one is the start's value.
    const OrderedJson values = values_json(text, option);
    (values.is_number() ? start : grid)[name] = values;
  }
  if (!start.empty()) description["start"] = start;
  if (!grid.empty()) description["grid"] = grid;
  if (!options.integrator.empty()) description["integrator"] = options.integrator;
  if (!options.boundary.empty()) {
    if (options.boundary_speeds.empty()) throw UsageError("--boundary needs --boundary-speeds");
    description["boundary"] = {{"push", options.boundary},
                               {"speeds", values_json(options.boundary_speeds, "--boundary-speeds")}};
  }
  constexpr std::string_view kBoundary = "boundary.";
  for (const auto& [field, value] : options.numbers) {
    if (!field.starts_with(kBoundary)) {
      description[field] = value;
      continue;
    }
    const std::string key = field.substr(kBoundary.size());
    if (!description.contains("boundary")) throw UsageError(concat({"--boundary-", key, " needs --boundary"}));
    description["boundary"][key] = value;
  }
  return description;
}

bool describes_a_study(const StudyOptions& options) {
  return !options.quantities.empty() || !options.numbers.empty() || !options.integrator.empty() ||
         !options.boundary.empty() || options.bicycle != "benchmark" || options.accept_measured_inertia;
}

/// One warning line on stderr for each body of a bicycle that breaks the triangle inequality
/// of principal moments: what "accept_measured_inertia" let through (stdout carries the report).
void warn_of_waived_inertias(const StudyDescription& description, const StudyOptions& options) {
  const char* waiver = options.accept_measured_inertia ? "--accept-measured-inertia" : "\"accept_measured_inertia\"";
  for (const std::string& warning : study::waived_inertia_warnings(description, waiver))
    std::fprintf(stderr, "whipple: warning: %s\n", printable(warning).c_str());
}

StudyDescription description_of(const StudyOptions& options) {
  if (!options.description.empty()) {
    if (describes_a_study(options))
      throw UsageError("a description file and options describing the study exclude each other: put them in the file");
    return study::read_study_description(options.description);
  }
  if (describes_a_study(options))
    return study::parse_study_description(description_from_options(options).dump(), "the command line",
                                          std::filesystem::current_path());
  if (options.resume) {  // the description the study's database holds
    const study::StudyDatabase database = study::StudyDatabase::open(options.output);
    return study::parse_study_description(database.identity().description,
                                          study::StudyDatabase::file_in(options.output).string(), {});
  }
  throw UsageError("no study described: give a description file, options such as --speed 1:10:0.5, or --resume");
}

/// `text` and spaces to `width`, one at least: a table's cell.
std::string cell(const std::string& text, std::size_t width) {
  return text + std::string(text.size() < width ? width - text.size() : 1, ' ');
}

std::string report_text(const std::string& dir, const StudyDescription& description,
                        const study::StudyRunReport& report, const study::StudyDatabase& database) {
  char line[256];
  std::string out = concat({"study: ", dir, " (", std::to_string(description.run_count()), " runs, ",
                            std::to_string(description.boundary_count()), " boundary speeds)\n"});
  std::snprintf(line, sizeof line,
                "this invocation: %ld rows in %.1f s (%ld present before); %.3g s of processor time per row\n",
                report.done_now, report.seconds, report.done_before,
                report.done_now > 0 ? report.cpu_seconds / static_cast<double>(report.done_now) : 0.0);
  out += line;
  out += "outcomes:";
  for (int o = 0; o <= static_cast<int>(study::Outcome::refused); ++o)
    out += concat({" ", to_string(static_cast<study::Outcome>(o)), " ",
                   std::to_string(report.outcomes[static_cast<std::size_t>(o)])});
  out += "\n";
  if (!description.boundary) return out;
  const study::StartQuantity push = description.boundary->push;
  out += concat({"boundary of the ", to_string(push), " push:\n", cell("bicycle", 12), cell("speed [m/s]", 14),
                 cell(concat({"recovers [", unit_of(push), "]"}), 24), cell("does not recover", 30),
                 "converged  other edges\n"});
  for (const study::BoundaryRecord& row : database.boundaries()) {
    const std::string above =
        row.does_not_recover ? concat({format_short(*row.does_not_recover), " (", to_string(*row.outcome_above), ")"})
                             : "none up to the maximum";
    std::string others;  // the edges below the top one, where the recovering pushes are no interval
    for (std::size_t i = 0; i + 1 < row.edges.size(); ++i)
      others += concat({i == 0 ? "" : ", ", format_short(row.edges[i].low), "..", format_short(row.edges[i].high)});
    out += concat({cell(row.bicycle, 12), cell(format_short(row.speed), 14),
                   cell(row.recovers ? format_short(*row.recovers) : "none", 24), cell(above, 30),
                   cell(row.converged ? "yes" : "NO", 11), others.empty() ? "-" : others, "\n"});
  }
  return out;
}

/// What rank 0 reads before the study runs: the description it shares with the other MPI
/// ranks (every rank ends if it refuses it), and the Python for the figures, if any.
struct Prepared {
  StudyDescription description;
  std::filesystem::path python;
};

Prepared prepare(const StudyOptions& options, const study::MpiWorld& world) {
  try {
    if (options.output.empty()) throw UsageError("--output DIR is required: the study's folder");
    if (options.jobs < 0 || options.jobs > kMaxJobs)
      throw UsageError(concat({"--jobs must be 0 (one per core) to ", std::to_string(kMaxJobs)}));
    if (options.rank0_jobs < -1 || options.rank0_jobs > kMaxJobs)
      throw UsageError(concat({"--rank0-jobs must be 0 (rank 0 computes nothing) to ", std::to_string(kMaxJobs)}));
    if (options.chunk < 1 || options.chunk > kMaxChunk)
      throw UsageError(concat({"--chunk must be 1 to ", std::to_string(kMaxChunk), " runs"}));
    Prepared prepared{description_of(options), {}};
    warn_of_waived_inertias(prepared.description, options);
    if (options.plot && study::has_study_figures(prepared.description)) prepared.python = find_python(options.python);
    world.share_description(study::canonical_json(prepared.description));
    return prepared;
  } catch (...) {
    world.share_description(std::nullopt);
    throw;
  }
}

/// The worker threads of each rank under MPI: --jobs, one by default (the launcher places one
/// rank per core).
int rank_jobs(const StudyOptions& options) { return options.jobs == 0 ? 1 : options.jobs; }

/// Rank 0's worker threads under MPI: --rank0-jobs, or by default those of every rank below
/// kRanksWithoutRank0Jobs ranks and none from there on.
int rank0_jobs_of(const StudyOptions& options, int ranks) {
  if (options.rank0_jobs >= 0) return options.rank0_jobs;
  return ranks < kRanksWithoutRank0Jobs ? rank_jobs(options) : 0;
}

}  // namespace

StudyResult study_command(const StudyOptions& options) {
  const study::MpiWorld world;
  if (world.rank() > 0) {  // a worker of rank 0, which reports
    if (const std::optional<std::string> canonical = world.receive_description())
      study::serve_study(*canonical, rank_jobs(options), world);
    return {};
  }
  const Prepared prepared = prepare(options, world);
  const StudyDescription& description = prepared.description;
  ProgressMeter meter;
  study::StudyRunOptions run_options;
  run_options.jobs = options.jobs;
  run_options.resume = options.resume;
  run_options.progress = [&meter](const study::StudyProgress& progress) { meter.update(progress); };
  study::StudyRunReport report;
  try {
    report = study::run_study(description, options.output, run_options,
                              {options.chunk, rank0_jobs_of(options, world.size())}, world);
  } catch (const std::exception& error) {
    if (world.size() > 1) {  // the other ranks wait for tasks: end them all
      std::fprintf(stderr, "whipple: %s\n", printable(error.what()).c_str());
      const auto* known = dynamic_cast<const Error*>(&error);
      world.abort(known != nullptr && known->kind() == ErrorKind::input ? 2 : 1);
    }
    throw;
  }
  meter.finish();

  const study::StudyDatabase database = study::StudyDatabase::open(options.output);
  StudyResult result;
  result.output = report_text(options.output, description, report, database);
  if (!prepared.python.empty()) {
    const auto figures = study::draw_study_figures(options.output, description, database, prepared.python);
    result.output += "figures:";
    for (const std::string& figure : figures) result.output += " " + figure;
    result.output += "\n";
  }
  const long failed = report.outcomes[static_cast<std::size_t>(study::Outcome::failed)];
  if (failed > 0) {
    result.status = kSimulationFailedStatus;
    // The first failed run, read from the cursor in constant memory (for_each_run).
    std::optional<study::RunRecord> first;
    database.for_each_run(
        [&first](const study::RunRecord& run) {
          if (!first) first = run;
        },
        "outcome = 'failed'");
    result.failure = concat({"study: ", std::to_string(failed), failed == 1 ? " run" : " runs", " ended failed"});
    if (first) result.failure += concat({"; the first, run ", std::to_string(first->run), ": ", first->message});
  }
  return result;
}

std::string study_status_command(const std::string& dir) {
  const study::StudyStatus status = study::study_status(dir);
  const study::StudyIdentity& identity = status.identity;
  std::string out = concat({"study: ", dir, ": ", std::to_string(status.runs_done), " of ",
                            std::to_string(identity.run_count), " runs, ", std::to_string(status.boundaries_done),
                            " of ", std::to_string(identity.boundary_count), " boundary speeds\noutcomes:"});
  for (std::size_t o = 0; o < study::kOutcomeCount; ++o)
    out += concat({" ", to_string(static_cast<study::Outcome>(o)), " ", std::to_string(status.outcomes[o])});
  out += "\n";
  const long runs_left = identity.run_count - status.runs_done;
  const long boundaries_left = identity.boundary_count - status.boundaries_done;
  if (status.writer_active) {
    out += "writer: active (a whipple process is writing the study)\n";
  } else if (runs_left > 0 || boundaries_left > 0) {
    out += concat({"writer: none; --resume would run ", std::to_string(runs_left), " runs and ",
                   std::to_string(boundaries_left), " boundary speeds\n"});
  } else {
    out += "writer: none; the study is complete\n";
  }
  return out;
}

std::string study_export_command(const std::string& dir, const std::string& file, const std::string& where) {
  const study::StudyDatabase database = study::StudyDatabase::open(dir);
  // Row by row from the database's cursor to the file: constant memory whatever the study's size.
  AtomicFileWriter csv(file);
  csv.write(study::runs_csv_header());
  long rows = 0;
  database.for_each_run(
      [&](const study::RunRecord& run) {
        csv.write(study::runs_csv_row(run));
        ++rows;
      },
      where);
  csv.commit();
  return concat({"wrote ", std::to_string(rows), " runs of ", std::to_string(database.identity().run_count),
                 where.empty() ? "" : concat({" (those with ", where, ")"}), " to ", file, "\n"});
}

namespace {

/// What `whipple study` and its subcommands read from the command line.
struct StudyCommandLine {
  StudyOptions study;
  std::string status_dir;    ///< study status DIR
  std::string export_dir;    ///< study export DIR
  std::string export_csv;    ///< study export --csv FILE
  std::string export_where;  ///< study export --where EXPR
  StudyShowOptions show;     ///< study show DIR --run K [--animation FILE]
};

}  // namespace

void add_study_command(CLI::App& app, ChosenCommand& chosen) {
  auto line = std::make_shared<StudyCommandLine>();
  StudyOptions& study = line->study;
  auto* command = app.add_subcommand(
      "study", "a nonlinear initial-condition study: outcome maps and the recoverable push, in a SQLite database");
  command->add_option("description", study.description, "the study's description (JSON; --example prints one)");
  command->add_option("--output", study.output, "the study's folder: study.sqlite, figures, CSV");
  command->add_flag("--resume", study.resume, "continue the study in --output, running only what it lacks");
  command->add_option("--jobs", study.jobs, "worker threads (default: one per core; under MPI one per rank)");
  command->add_option("--chunk", study.chunk,
                      "under MPI: the most runs handed to a rank at a time (default 64); the rows do not depend on it");
  command->add_option("--rank0-jobs", study.rank0_jobs,
                      "under MPI: rank 0's worker threads beside its writing (default: --jobs's below 16 ranks, 0 from "
                      "16 on)");
  command->add_flag_callback(
      "--no-plot", [&study] { study.plot = false; }, "do not draw the figures");
  command->add_option("--python", study.python, "the Python that draws the figures (as for validate)");
  command->add_flag_callback(
      "--example", [&chosen] { chosen.run = [] { return CommandOutput(whipple::study::example_description()); }; },
      "print a commented description with every field and its default");
  add_bicycle_option(command, study.bicycle, study.accept_measured_inertia);
  const std::pair<const char*, const char*> quantities[] = {
      {"speed", "forward speed [m/s]"},   {"lean", "lean phi [rad]"},           {"steer", "steer delta [rad]"},
      {"lean-rate", "lean rate [rad/s]"}, {"steer-rate", "steer rate [rad/s]"}, {"yaw", "yaw psi [rad]"}};
  for (const auto& [name, what] : quantities) {
    std::string field = name;
    std::replace(field.begin(), field.end(), '-', '_');
    command->add_option_function<std::string>(
        concat({"--", name}), [&study, field](const std::string& text) { study.quantities.emplace_back(field, text); },
        concat({"start ", what, ": one value, or START:STOP:STEP or V1,V2,... for an axis of the grid"}));
  }
  const std::pair<const char*, const char*> numbers[] = {
      {"max-duration", "each run goes on until its outcome is decided, up to this [s] (default 60)"},
      {"output-step", "between the samples judged [s] (default 0.01)"},
      {"fall-limit", "|phi| that ends a run fallen [rad] (default 1.2)"},
      {"rtol", "relative tolerance (default 1e-8)"},
      {"atol", "absolute tolerance (default 1e-10)"},
      {"boundary-max", "the largest push tried (default 4)"},
      {"boundary-tolerance", "the boundary's bracket at the end (default 1e-3)"},
      {"boundary-scan", "intervals of the scan of [0, max] before bisecting (default 40)"}};
  for (const auto& [name, what] : numbers) {
    std::string field = name;
    std::replace(field.begin(), field.end(), '-', '_');
    if (field.rfind("boundary_", 0) == 0) field = "boundary." + field.substr(9);
    command
        ->add_option_function<double>(
            concat({"--", name}), [&study, field](double x) { study.numbers.emplace_back(field, x); }, what)
        ->check(kFinite);
  }
  // Hidden: the fixed-duration rules' option, refused by the description's reader, which says why.
  command->add_option_function<double>("--duration", [&study](double x) { study.numbers.emplace_back("duration", x); })
      ->group("");
  command->add_option("--integrator", study.integrator, "erk (the studies' default) or ida")
      ->check(CLI::IsMember({"ida", "erk"}));
  command->add_option("--boundary", study.boundary,
                      "search the largest push that recovers: lean_rate, steer_rate, lean or steer");
  command->add_option("--boundary-speeds", study.boundary_speeds,
                      "the boundary's speeds, START:STOP:STEP or V1,V2,... [m/s]");
  command->footer(
      "Exit status: 0 when the study ran (whatever its outcomes), 2 for refused input or a "
      "folder that holds another study, 3 when a run ended failed.");
  command->callback([line, &chosen] {
    if (chosen.run) return;  // --example, or study status, show or export (their callbacks run first)
    chosen.run = [line] {
      StudyResult result = study_command(line->study);
      return CommandOutput(std::move(result.output), result.status, std::move(result.failure));
    };
  });
  auto* status_command = command->add_subcommand("status",
                                                 "rows done, outcomes so far and the writer of a study, "
                                                 "while it runs or after it stopped");
  status_command->add_option("dir", line->status_dir, "the study's folder")->required();
  status_command->callback(
      [line, &chosen] { chosen.run = [line] { return CommandOutput(study_status_command(line->status_dir)); }; });
  auto* show_command = command->add_subcommand(
      "show", "run one run of a study again from its description, checked bit for bit against its row");
  show_command->add_option("dir", line->show.dir, "the study's folder")->required();
  show_command->add_option("--run", line->show.run, "the run's index (as in the runs' CSV), from 0")->required();
  show_command->add_option("--animation", line->show.animation,
                           "write the run as a 3D animation to FILE.html (docs/animation.md)");
  show_command->footer(
      "Exit status: 0 when the rerun's row is the database's, 3 when it differs (no page written), 2 for a run "
      "the study does not have.");
  show_command->callback([line, &chosen] {
    chosen.run = [line] {
      StudyResult result = study_show_command(line->show);
      return CommandOutput(std::move(result.output), result.status, std::move(result.failure));
    };
  });
  auto* export_command = command->add_subcommand("export", "write a study's runs as CSV, units in the header");
  export_command->add_option("dir", line->export_dir, "the study's folder")->required();
  export_command->add_option("--csv", line->export_csv, "the CSV file to write")->required();
  export_command->add_option("--where", line->export_where,
                             "only the runs for which this SQL expression on the columns holds, e.g. "
                             "\"outcome = 'recovered' AND speed BETWEEN 4 AND 6\"");
  export_command->callback([line, &chosen] {
    chosen.run = [line] {
      return CommandOutput(study_export_command(line->export_dir, line->export_csv, line->export_where));
    };
  });
}

}  // namespace whipple::app
