#include "app/study_command.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/progress_meter.hpp"
#include "app/simulate_command.hpp"  // kSimulationFailedStatus
#include "app/speed_list.hpp"
#include "app/usage_error.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/study/study_database.hpp"
#include "whipple/study/study_figures.hpp"
#include "whipple/study/study_mpi.hpp"
#include "whipple/study/study_runner.hpp"

namespace whipple::app {
namespace {

using OrderedJson = nlohmann::ordered_json;
using study::StudyDescription;

/// Whether an option's text is several values (a range or a list) rather than one.
bool is_values(const std::string& text) {
  return text.find(':') != std::string::npos || text.find(',') != std::string::npos;
}

/// START:STOP:STEP as the description writes it, V1,V2,... as an array of numbers.
OrderedJson values_json(const std::string& text, const std::string& option) {
  if (text.find(',') == std::string::npos) return text;
  return parse_speed_list(text, option);
}

/// The description the options give: a quantity with ':' or ',' is a grid axis, a number
/// the start's value; "outcome.x" and "boundary.x" numbers go into those objects.
OrderedJson description_from_options(const StudyOptions& options) {
  OrderedJson description = {{"bicycle", options.bicycle}};
  OrderedJson start = OrderedJson::object(), grid = OrderedJson::object();
  for (const auto& [name, text] : options.quantities) {
    std::string option = "--" + name;  // lean_rate: --lean-rate
    std::replace(option.begin(), option.end(), '_', '-');
    if (is_values(text)) {
      grid[name] = values_json(text, option);
    } else {
      start[name] = parse_number(text, option);
    }
  }
  if (!start.empty()) description["start"] = start;
  if (!grid.empty()) description["grid"] = grid;
  if (!options.integrator.empty()) description["integrator"] = options.integrator;
  if (!options.boundary.empty()) {
    if (options.boundary_speeds.empty()) throw UsageError("--boundary needs --boundary-speeds");
    description["boundary"] = {{"push", options.boundary}, {"speeds", values_json(options.boundary_speeds, "--boundary-speeds")}};
  }
  for (const auto& [field, value] : options.numbers) {
    const std::size_t dot = field.find('.');
    if (dot == std::string::npos) {
      description[field] = value;
    } else {
      const std::string object = field.substr(0, dot);
      if (object == "boundary" && !description.contains("boundary"))
        throw UsageError("--boundary-" + field.substr(dot + 1) + " needs --boundary");
      description[object][field.substr(dot + 1)] = value;
    }
  }
  return description;
}

bool describes_a_study(const StudyOptions& options) {
  return !options.quantities.empty() || !options.numbers.empty() || !options.integrator.empty() ||
         !options.boundary.empty() || options.bicycle != "benchmark";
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

std::string report_text(const std::string& dir, const StudyDescription& description,
                        const study::StudyRunReport& report, const study::StudyDatabase& database) {
  char line[256];
  std::string out = "study: " + dir + " (" + std::to_string(description.run_count()) + " runs, " +
                    std::to_string(description.boundary_count()) + " boundary speeds)\n";
  std::snprintf(line, sizeof line, "this invocation: %ld rows in %.1f s (%ld present before); %.3g s of processor time per row\n",
                report.done_now, report.seconds, report.done_before,
                report.done_now > 0 ? report.cpu_seconds / static_cast<double>(report.done_now) : 0.0);
  out += line;
  out += "outcomes:";
  for (int o = 0; o <= static_cast<int>(study::Outcome::refused); ++o)
    out += std::string(" ") + to_string(static_cast<study::Outcome>(o)) + " " +
           std::to_string(report.outcomes[static_cast<std::size_t>(o)]);
  out += "\n";
  if (description.boundary) {
    const study::StartQuantity push = description.boundary->push;
    std::snprintf(line, sizeof line, "%-10s %-22s %-22s %s\n", "bicycle", "speed [m/s]",
                  (std::string("recovers [") + unit_of(push) + "]").c_str(), "does not recover");
    out += std::string("boundary of the ") + to_string(push) + " push:\n" + line;
    for (const study::BoundaryRecord& row : database.boundaries()) {
      std::snprintf(line, sizeof line, "%-10s %-22s %-22s %s\n", row.bicycle.c_str(), format_short(row.speed).c_str(),
                    row.recovers ? format_short(*row.recovers).c_str() : "none",
                    row.does_not_recover ? (format_short(*row.does_not_recover) + " (" +
                                            to_string(*row.outcome_above) + ")").c_str()
                                         : "none up to the maximum");
      out += line;
    }
  }
  return out;
}

/// The description rank 0 reads and shares with the other MPI ranks (every rank ends if it
/// refuses it).
StudyDescription shared_description(const StudyOptions& options, const study::MpiSession& session) {
  try {
    if (options.output.empty()) throw UsageError("--output DIR is required: the study's folder");
    if (options.jobs < 0) throw UsageError("--jobs must be 0 (one per core) or more");
    StudyDescription description = description_of(options);
    session.share_description(study::canonical_json(description));
    return description;
  } catch (...) {
    session.share_description(std::nullopt);
    throw;
  }
}

}  // namespace

StudyResult study_command(const StudyOptions& options) {
  const study::MpiSession session;
  if (session.rank() > 0) {  // a worker of rank 0, which reports
    if (const std::optional<std::string> canonical = session.receive_description())
      study::serve_study(study::parse_study_description(*canonical, "the description of MPI rank 0", {}), session);
    return {};
  }
  const StudyDescription description = shared_description(options, session);
  ProgressMeter meter;
  study::StudyRunOptions run_options;
  // Under MPI one worker per rank: the launcher places one rank per core.
  run_options.jobs = options.jobs == 0 && session.size() > 1 ? 1 : options.jobs;
  run_options.resume = options.resume;
  run_options.progress = [&meter](const study::StudyProgress& progress) { meter.update(progress); };
  study::StudyRunReport report;
  try {
    report = study::run_study(description, options.output, run_options, session);
  } catch (const Error& error) {
    if (session.size() > 1) {  // the other ranks wait for tasks: end them all
      std::fprintf(stderr, "whipple: %s\n", error.what());
      session.abort(error.kind() == ErrorKind::input ? 2 : 1);
    }
    throw;
  }
  meter.finish();

  const study::StudyDatabase database = study::StudyDatabase::open(options.output);
  StudyResult result;
  result.output = report_text(options.output, description, report, database);
  if (options.plot) {
    const auto figures = study::draw_study_figures(options.output, description, database, find_python(options.python));
    result.output += "figures:";
    for (const std::string& figure : figures) result.output += " " + figure;
    result.output += "\n";
  }
  if (report.outcomes[static_cast<std::size_t>(study::Outcome::failed)] > 0) result.status = kSimulationFailedStatus;
  return result;
}

std::string study_export_command(const std::string& dir, const std::string& file) {
  const study::StudyDatabase database = study::StudyDatabase::open(dir);
  const std::vector<study::RunRecord> runs = database.runs();
  write_file_atomically(file, study::runs_csv(runs));
  return "wrote " + std::to_string(runs.size()) + " runs of " + std::to_string(database.identity().run_count) +
         " to " + file + "\n";
}

}  // namespace whipple::app
