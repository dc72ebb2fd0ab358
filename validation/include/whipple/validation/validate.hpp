// `whipple validate`: every check against the paper, the figures, and the report files.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "whipple/validation/report.hpp"

namespace whipple::validation {

struct ValidateOptions {
  std::filesystem::path output_dir{"validation-output"};  ///< created if missing
  std::filesystem::path reference_dir;                    ///< the paper's values; empty: data_directory() / "reference"
  std::filesystem::path python;  ///< the interpreter for the figures; empty: find_python's search
  /// Called with one line as each step starts (the command prints it on stderr).
  std::function<void(const std::string&)> progress;
};

/// Runs every section, writes the CSVs and figures, report.md and report.json to
/// options.output_dir (each file whole, through a rename), and returns the report.
/// @throws ReferenceDataError for a missing or malformed reference file,
///   OutputError when a file cannot be written or the figures cannot be drawn.
Report validate(const ValidateOptions& options);

}  // namespace whipple::validation
