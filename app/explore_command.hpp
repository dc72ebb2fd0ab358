// `whipple explore`: the explorer page of a bicycle, where the browser runs the nonlinear model
// itself (whipple/animation/explorer_page.hpp; docs/explore.md).
#pragma once

#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

struct ExploreOptions {
  std::string bicycle{"benchmark"};      ///< built-in name or parameter file path
  bool accept_measured_inertia = false;  ///< --accept-measured-inertia (bicycle_loading.hpp)
  std::string output;                    ///< FILE.html
};

std::string explore_command(const ExploreOptions& options);

void add_explore_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
