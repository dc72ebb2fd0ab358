#include "validate_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <utility>

#include "cli_options.hpp"
#include "whipple/validation/report_markdown.hpp"
#include "whipple/validation/validate.hpp"

namespace whipple::app {

ValidateResult validate_command(const ValidateCommandOptions& options) {
  validation::ValidateOptions run;
  run.output_dir = options.output;
  run.reference_dir = options.reference;
  run.python = options.python;
  int step = 0;
  run.progress = [&step](const std::string& line) {
    std::cerr << "whipple validate [" << ++step << "] " << line << std::endl;
  };
  const validation::Report report = validation::validate(run);
  // An optional output: validate still succeeds, and says so once on stderr (and in report.md).
  if (!report.animation_page_missing.empty())
    std::cerr << "whipple validate: the animation page figure4.html was not written: " << report.animation_page_missing
              << std::endl;
  std::string out = validation::report_text(report);
  out += "report: " + (run.output_dir / "report.md").string() + ", " + (run.output_dir / "report.json").string() + "\n";
  return {out, report.pass() ? 0 : 1};
}

void add_validate_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<ValidateCommandOptions>();
  auto* command =
      app.add_subcommand("validate", "the paper reproduced: every check, report.md, report.json and the figures");
  command->add_option("--output", options->output, "the folder for the report files and figures")
      ->default_val("validation-output");
  command->add_option("--reference", options->reference,
                      "the folder of the paper's values (default: data/reference of the installed data)");
  command->add_option("--python", options->python,
                      "the Python that draws the figures (default: $WHIPPLE_PYTHON, else the first python3 on PATH "
                      "with matplotlib)");
  command->callback([options, &chosen] {
    chosen.run = [options] {
      ValidateResult result = validate_command(*options);
      return CommandOutput(std::move(result.output), result.status);
    };
  });
}

}  // namespace whipple::app
