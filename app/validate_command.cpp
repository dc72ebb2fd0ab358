#include "validate_command.hpp"

#include <iostream>

#include "whipple/validation/report_markdown.hpp"
#include "whipple/validation/validate.hpp"

namespace whipple::app {

ValidateResult validate_command(const ValidateCommandOptions& options) {
  validation::ValidateOptions run;
  run.output_dir = options.output;
  run.reference_dir = options.reference;
  run.python = options.python;
  int step = 0;
  run.progress = [&step](const std::string& line) { std::cerr << "whipple validate [" << ++step << "] " << line << std::endl; };
  const validation::Report report = validation::validate(run);
  std::string out = validation::report_text(report);
  out += "report: " + (run.output_dir / "report.md").string() + ", " + (run.output_dir / "report.json").string() + "\n";
  return {out, report.pass() ? 0 : 1};
}

}  // namespace whipple::app
