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

  StudyOptions study;
  std::string study_export_dir, study_export_csv, study_export_where, study_status_dir;
  {
    auto* command = app.add_subcommand("study", "a nonlinear initial-condition study: outcome maps and the recoverable push, in a SQLite database");
    command->add_option("description", study.description, "the study's description (JSON; --example prints one)");
    command->add_option("--output", study.output, "the study's folder: study.sqlite, figures, CSV");
    command->add_flag("--resume", study.resume, "continue the study in --output, running only what it lacks");
    command->add_option("--jobs", study.jobs, "worker threads (default: one per core)");
    command->add_flag_callback("--no-plot", [&] { study.plot = false; }, "do not draw the figures");
    command->add_option("--python", study.python, "the Python that draws the figures (as for validate)");
    command->add_flag_callback("--example", [&] { chosen.run = [] { return CommandOutput(whipple::study::example_description()); }; },
                               "print a commented description with every field and its default");
    add_bicycle_option(command, study.bicycle, study.accept_measured_inertia);
    const std::pair<const char*, const char*> quantities[] = {
        {"speed", "forward speed [m/s]"}, {"lean", "lean phi [rad]"}, {"steer", "steer delta [rad]"},
        {"lean-rate", "lean rate [rad/s]"}, {"steer-rate", "steer rate [rad/s]"}, {"yaw", "yaw psi [rad]"}};
    for (const auto& [name, what] : quantities) {
      std::string field = name;
      std::replace(field.begin(), field.end(), '-', '_');
      command->add_option_function<std::string>(
          std::string("--") + name, [&study, field](const std::string& text) { study.quantities.emplace_back(field, text); },
          std::string("start ") + what + ": one value, or START:STOP:STEP or V1,V2,... for an axis of the grid");
    }
    const std::pair<const char*, const char*> numbers[] = {
        {"max-duration", "each run goes on until its outcome is decided, up to this [s] (default 60)"},
        {"output-step", "between the samples judged [s] (default 0.01)"},
        {"fall-limit", "|phi| that ends a run fallen [rad] (default 1.2)"}, {"rtol", "relative tolerance (default 1e-8)"},
        {"atol", "absolute tolerance (default 1e-10)"}, {"boundary-max", "the largest push tried (default 4)"},
        {"boundary-tolerance", "the boundary's bracket at the end (default 1e-3)"},
        {"boundary-scan", "intervals of the scan of [0, max] before bisecting (default 40)"}};
    for (const auto& [name, what] : numbers) {
      std::string field = name;
      std::replace(field.begin(), field.end(), '-', '_');
      if (field.rfind("boundary_", 0) == 0) field = "boundary." + field.substr(9);
      command->add_option_function<double>(
          std::string("--") + name, [&study, field](double x) { study.numbers.emplace_back(field, x); }, what)
          ->check(kFinite);
    }
    // Hidden: the fixed-duration rules' option, refused by the description's reader, which says why.
    command->add_option_function<double>("--duration", [&study](double x) { study.numbers.emplace_back("duration", x); })
        ->group("");
    command->add_option("--integrator", study.integrator, "erk (the studies' default) or ida")
        ->check(CLI::IsMember({"ida", "erk"}));
    command->add_option("--boundary", study.boundary, "search the largest push that recovers: lean_rate, steer_rate, lean or steer");
    command->add_option("--boundary-speeds", study.boundary_speeds, "the boundary's speeds, START:STOP:STEP or V1,V2,... [m/s]");
    command->footer("Exit status: 0 when the study ran (whatever its outcomes), 2 for refused input or a "
                    "folder that holds another study, 3 when a run ended failed.");
    command->callback([&] {
      if (chosen.run) return;  // --example, or study status or export
      chosen.run = [&] {
        StudyResult result = study_command(study);
        return CommandOutput(std::move(result.output), result.status, std::move(result.failure));
      };
    });
    auto* status_command = command->add_subcommand("status", "rows done, outcomes so far and the writer of a study, "
                                                             "while it runs or after it stopped");
    status_command->add_option("dir", study_status_dir, "the study's folder")->required();
    status_command->callback([&] { chosen.run = [&] { return CommandOutput(study_status_command(study_status_dir)); }; });
    auto* export_command = command->add_subcommand("export", "write a study's runs as CSV, units in the header");
    export_command->add_option("dir", study_export_dir, "the study's folder")->required();
    export_command->add_option("--csv", study_export_csv, "the CSV file to write")->required();
    export_command->add_option("--where", study_export_where,
                               "only the runs for which this SQL expression on the columns holds, e.g. "
                               "\"outcome = 'recovered' AND speed BETWEEN 4 AND 6\"");
    export_command->callback([&] {
      chosen.run = [&] { return CommandOutput(study_export_command(study_export_dir, study_export_csv, study_export_where)); };
    });
  }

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
