#include "explore_command.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <memory>

#include "bicycle_loading.hpp"
#include "bicycle_model.hpp"
#include "cli_options.hpp"
#include "usage_error.hpp"
#include "whipple/animation/explorer_page.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/installation.hpp"

namespace whipple::app {

std::string explore_command(const ExploreOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  nonlinear_model(bicycle);  // refuses, naming the bicycle, what the model cannot represent
  const std::filesystem::path module = share_directory() / "whipple_explorer.js";
  if (!std::filesystem::exists(module))
    throw UsageError(concat({"explore: the page's WebAssembly module ", module.string(),
                             " is missing: it comes from the WHIPPLE_WASM build (docs/explore.md)"}));
  animation::write_explorer_page(options.output, bicycle);
  return concat({"wrote ", options.output, "\n"});
}

void add_explore_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<ExploreOptions>();
  auto* command = app.add_subcommand(
      "explore", "a page that runs the nonlinear model in the browser: start, torques and parameters editable");
  add_bicycle_option(command, options->bicycle, options->accept_measured_inertia);
  command->add_option("--output", options->output, "FILE.html, the page (self-contained)")->required();
  command->callback(
      [options, &chosen] { chosen.run = [options] { return CommandOutput(explore_command(*options)); }; });
}

}  // namespace whipple::app
