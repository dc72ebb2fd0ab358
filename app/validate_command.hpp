// `whipple validate [--output DIR]`: the paper reproduced as a report with figures.
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct ValidateCommandOptions {
  std::string output{"validation-output"};  ///< the folder the report files go to
  std::string reference;                    ///< the folder of the paper's values; empty: the installed data/reference
  std::string python;                       ///< the Python for the figures; empty: found at run time
};

struct ValidateResult {
  std::string output;  ///< the tables for stdout
  int status{};        ///< 0 only if every check passes, else 1
};

/// Runs the validation with a progress line per step on stderr and writes the report files.
/// @throws validation::ReferenceDataError, OutputError.
ValidateResult validate_command(const ValidateCommandOptions& options);

/// `whipple validate` registered on `app`, its options read into a ValidateCommandOptions;
/// its callback leaves validate_command's run in `chosen`.
void add_validate_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
