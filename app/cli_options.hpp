// What the subcommands' registrations share (each command's file registers its own
// subcommand on the CLI11 app, and app/main.cpp assembles them): the work the chosen
// subcommand leaves for main to run once the command line has parsed, and the options that
// several subcommands take.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "linear_commands.hpp"  // OutputFormat
#include "uncertainty_options.hpp"

namespace whipple::app {

/// What a subcommand's work prints and the status the command exits with.
struct CommandOutput {
  explicit CommandOutput(std::string output_text, int exit_status = 0, std::string failure_text = {})
      : output(std::move(output_text)), status(exit_status), failure(std::move(failure_text)) {}

  std::string output;   ///< the whole text for stdout
  int status;           ///< validate: 1 when a check fails; simulate, study: 3 when a run failed
  std::string failure;  ///< a failed run's reason (simulate, study), for stderr too; else empty
};

/// The subcommand the command line chose. Its callback, called by CLI11 during the parse,
/// leaves its work in `run`; main runs it after the parse, mapping its errors to exit statuses
/// by their kind. Each registration keeps its command's options in a std::shared_ptr that the
/// subcommand's callback and the work hold, so that they live as long as the CLI::App.
struct ChosenCommand {
  std::function<CommandOutput()> run;
};

/// Rejects what CLI11 would accept as a double but the physics cannot use: inf, nan.
extern const CLI::Validator kFinite;

/// --bicycle and --accept-measured-inertia (app/bicycle_loading.hpp; `study` writes the
/// waiver into its description).
void add_bicycle_option(CLI::App* command, std::string& bicycle, bool& accept_measured_inertia);

/// --uncertainty, --samples, --seed, --threads (and for eigen --figure, --python).
void add_uncertainty_options(CLI::App* command, UncertaintyOptions& options, bool with_figure);

/// --speed V and --speeds START:STOP:STEP, which exclude each other, each setting `speeds`;
/// returns --speed.
CLI::Option* add_speed_options(CLI::App* command, std::vector<double>& speeds);

/// --figure DIR (described by `help`) and --python PY, which needs it; returns --figure.
CLI::Option* add_figure_option(CLI::App* command, std::string& figure, std::string& python, const std::string& help);

/// --json, and with `with_csv` --csv (one row per speed), which excludes it.
void add_format_flags(CLI::App* command, OutputFormat& format, bool with_csv);

}  // namespace whipple::app
