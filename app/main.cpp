// The `whipple` command: parses the command line (CLI11 lives in this file alone), runs one
// subcommand and prints its output whole. Bad input, from the command line or from a file,
// exits with status 2 and one line on stderr; stdout then stays empty.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include "app/cli_options.hpp"
#include "app/eom_command.hpp"
#include "app/linear_commands.hpp"
#include "app/linearize_command.hpp"
#include "app/simulate_command.hpp"
#include "app/speed_list.hpp"
#include "app/study_command.hpp"
#include "app/turn_command.hpp"
#include "app/turns_command.hpp"
#include "app/usage_error.hpp"
#include "app/validate_command.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/printable_text.hpp"
#include "whipple/common/version.hpp"
#include "whipple/study/study_description.hpp"

int main(int argc, char** argv) {
  using namespace whipple::app;
  CLI::App app{"whipple: the Whipple bicycle model of Meijaard, Papadopoulos, Ruina and Schwab (2007)"};
  app.set_version_flag("--version", WHIPPLE_VERSION);
  app.require_subcommand(1);
  ChosenCommand chosen;

  add_params_command(app, chosen);
  add_matrices_command(app, chosen);
  add_eigen_command(app, chosen);
  add_speeds_command(app, chosen);

  add_simulate_command(app, chosen);

  add_study_command(app, chosen);

  add_validate_command(app, chosen);
  add_eom_command(app, chosen);
  add_linearize_command(app, chosen);

  TurnOptions turn;
  {
    auto* command = app.add_subcommand("turn", "the steady turns of the nonlinear model fixed by two of lean, steer, speed, steer torque");
    add_bicycle_option(command, turn.bicycle, turn.accept_measured_inertia);
    const std::pair<const char*, std::optional<double>*> given[] = {
        {"--lean", &turn.lean}, {"--steer", &turn.steer}, {"--speed", &turn.speed}, {"--steer-torque", &turn.steer_torque}};
    const char* units[] = {"lean phi [rad]", "steer delta [rad]", "forward speed v [m/s]", "steer torque T_delta [N m]"};
    for (std::size_t i = 0; i < std::size(given); ++i) {
      std::optional<double>* value = given[i].second;
      command->add_option_function<double>(given[i].first, [value](double x) { *value = x; }, units[i])->check(kFinite);
    }
    command->add_option_function<std::string>(
        "--method", [&](const std::string& text) { turn.method = parse_turn_method(text); },
        "the linearization about each turn: ad (automatic differentiation, default) or fd (central differences)");
    add_format_flags(command, turn.format, false);
    command->footer("Give two of --lean, --steer, --speed, --steer-torque, --lean or --steer among them. "
                    "No turn is not an error: exit status 0 with the reason.");
    command->callback([&] { chosen.run = [&] { return CommandOutput(turn_command(turn)); }; });
  }

  TurnsOptions turns;
  {
    auto* command = app.add_subcommand("turns", "the families of steady turns, hands-free or at one speed, and their stable parts");
    add_bicycle_option(command, turns.bicycle, turns.accept_measured_inertia);
    command->add_flag("--hands-free", turns.hands_free, "the turns without steer torque, each at the speed it needs");
    command->add_option_function<double>(
        "--speed", [&](double v) { turns.speed = v; }, "the turns at forward speed v [m/s], each with the torque it needs")
        ->check(kFinite);
    command->add_option_function<double>(
        "--step", [&](double h) { turns.step = h; }, "between a family's points in the lean-steer plane [rad] (default 0.01)")
        ->check(kFinite);
    command->add_option_function<double>(
        "--max-speed", [&](double v) { turns.max_speed = v; }, "hands-free turns faster than this are left out [m/s] (default 20)")
        ->check(kFinite);
    command->add_option("--csv", turns.csv, "write every point to FILE (CSV, header with units)");
    command->add_option("--figures", turns.figures, "draw the families into DIR (PNG and SVG, with the CSV behind them)");
    command->add_option("--python", turns.python, "the Python that draws the figures (as for validate)");
    add_format_flags(command, turns.format, false);
    command->footer("Give exactly one of --hands-free and --speed V.");
    command->callback([&] { chosen.run = [&] { return CommandOutput(turns_command(turns)); }; });
  }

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
