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

  ValidateCommandOptions validate;
  {
    auto* command = app.add_subcommand("validate", "the paper reproduced: every check, report.md, report.json and the figures");
    command->add_option("--output", validate.output, "the folder for the report files and figures")
        ->default_val("validation-output");
    command->add_option("--reference", validate.reference,
                        "the folder of the paper's values (default: data/reference of the installed data)");
    command->add_option("--python", validate.python,
                        "the Python that draws the figures (default: $WHIPPLE_PYTHON, else the first python3 on PATH with matplotlib)");
    command->callback([&] {
      chosen.run = [&] {
        ValidateResult result = validate_command(validate);
        return CommandOutput(std::move(result.output), result.status);
      };
    });
  }

  EomOptions eom;
  {
    auto* command = app.add_subcommand("eom", "the nonlinear equations of motion at one state: pitch, rates, accelerations, contact forces");
    add_bicycle_option(command, eom.bicycle, eom.accept_measured_inertia);
    command->add_option("--coordinates", eom.coordinates, "x_P,y_P,psi,phi,delta,theta_R,theta_F [m, m, rad, rad, rad, rad, rad]")
        ->required();
    command->add_option("--speeds", eom.speeds, "phi_dot,delta_dot,theta_R_dot [rad/s] (forward: theta_R_dot = -v / rR)")
        ->required();
    add_format_flags(command, eom.format, false);
    command->callback([&] { chosen.run = [&] { return CommandOutput(eom_command(eom)); }; });
  }

  LinearizeOptions linearize;
  {
    auto* command = app.add_subcommand("linearize", "the nonlinear model linearized numerically (fd, ad) and checked against Appendix A");
    add_bicycle_option(command, linearize.bicycle, linearize.accept_measured_inertia);
    command->add_option_function<std::string>(
        "--speeds", [&](const std::string& text) { linearize.speeds = parse_speed_list(text); },
        "V1,V2,... [m/s] (default 0,1,...,10; one at least nonzero)");
    command->add_option_function<std::string>(
        "--method", [&](const std::string& text) { linearize.method = parse_linearize_method(text); },
        "fd (central differences), ad (automatic differentiation) or both (default)");
    add_format_flags(command, linearize.format, false);
    command->callback([&] { chosen.run = [&] { return CommandOutput(linearize_command(linearize)); }; });
  }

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
