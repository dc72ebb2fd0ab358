// The `whipple` command: assembles the subcommands (each command's file registers its own,
// app/cli_options.hpp), parses the command line, runs the chosen subcommand and prints its
// output whole. Bad input, from the command line or from a file, exits with status 2 and one
// line on stderr; stdout then stays empty.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "bode_command.hpp"
#include "cli_options.hpp"
#include "draw_command.hpp"
#include "eom_command.hpp"
#include "explore_command.hpp"
#include "linear_commands.hpp"
#include "linearize_command.hpp"
#include "modes_command.hpp"
#include "simulate_command.hpp"
#include "study_command.hpp"
#include "turn_command.hpp"
#include "turns_command.hpp"
#include "validate_command.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/printable_text.hpp"
#include "whipple/common/version.hpp"

int main(int argc, char** argv) {
  using namespace whipple::app;
  CLI::App app{"whipple: the Whipple bicycle model of Meijaard, Papadopoulos, Ruina and Schwab (2007)"};
  app.set_version_flag("--version", WHIPPLE_VERSION);
  app.require_subcommand(1);
  ChosenCommand chosen;
  // The order of whipple --help.
  add_params_command(app, chosen);
  add_matrices_command(app, chosen);
  add_eigen_command(app, chosen);
  add_speeds_command(app, chosen);
  add_bode_command(app, chosen);
  add_modes_command(app, chosen);
  add_simulate_command(app, chosen);
  add_study_command(app, chosen);
  add_validate_command(app, chosen);
  add_eom_command(app, chosen);
  add_draw_command(app, chosen);
  add_explore_command(app, chosen);
  add_linearize_command(app, chosen);
  add_turn_command(app, chosen);
  add_turns_command(app, chosen);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    if (error.get_exit_code() == 0) return app.exit(error);  // --help, --version
    std::cerr << "whipple: " << whipple::printable(error.what()) << " (see whipple --help)\n";
    return 2;
  } catch (const whipple::Error& error) {
    std::cerr << "whipple: " << error.what() << "\n";
    return 2;
  }

  try {
    const CommandOutput result = chosen.run();
    // A failed run's reason on stderr as well as in the summary on stdout, for scripts that read stderr.
    if (!result.failure.empty()) std::cerr << "whipple: " << whipple::printable(result.failure) << "\n";
    std::cout << result.output << std::flush;
    return result.status;
  } catch (const whipple::Error& error) {
    std::cerr << "whipple: " << error.what() << "\n";
    return error.kind() == whipple::ErrorKind::input ? 2 : 1;
  } catch (const std::exception& error) {
    std::cerr << "whipple: internal error: " << whipple::printable(error.what()) << "\n";
    return 1;
  }
}
