// `whipple validate [--output DIR]`: the paper reproduced as a report with figures.
#pragma once

#include <string>

namespace whipple::app {

struct ValidateCommandOptions {
  std::string output{"validation-output"};  ///< the folder the report files go to
  std::string reference;  ///< the folder of the paper's values; empty: the installed data/reference
  std::string python;     ///< the Python for the figures; empty: found at run time
};

struct ValidateResult {
  std::string output;  ///< the tables for stdout
  int status{};        ///< 0 only if every check passes, else 1
};

/// Runs the validation with a progress line per step on stderr and writes the report files.
/// @throws validation::ReferenceDataError, OutputError.
ValidateResult validate_command(const ValidateCommandOptions& options);

}  // namespace whipple::app
