#include "turn_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iterator>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "bicycle_loading.hpp"
#include "bicycle_model.hpp"
#include "cli_options.hpp"
#include "contact_forces_output.hpp"
#include "text_format.hpp"
#include "turn_animation.hpp"
#include "turn_output.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/nonlinear_json.hpp"
#include "whipple/turns/speed_held_stability.hpp"
#include "whipple/turns/turn_search.hpp"

namespace whipple::app {
namespace {

/// The options by the library's names of their quantities (TurnRequest::validate).
constexpr OptionName kTurnOptionNames[] = {
    {"lean phi", "--lean"}, {"steer delta", "--steer"}, {"speed v", "--speed"}, {"steer torque", "--steer-torque"}};

/// The given quantities by their keys in the turn's JSON, with their text names and units.
struct Given {
  const char* key;
  const char* name;
  const char* unit;
  const char* option;
  const std::optional<double>& value;
};

std::vector<Given> given_quantities(const TurnOptions& options) {
  const std::vector<Given> all = {{"phi", "lean phi", "rad", "--lean", options.lean},
                                  {"delta", "steer delta", "rad", "--steer", options.steer},
                                  {"v", "forward speed v", "m/s", "--speed", options.speed},
                                  {"T_delta", "steer torque T_delta", "N m", "--steer-torque", options.steer_torque}};
  std::vector<Given> given;
  for (const Given& g : all)
    if (g.value) given.push_back(g);
  return given;
}

std::string turn_text(const SteadyTurn& turn, const SpeedHeldStability* speed_held) {
  std::string out;
  char line[160];
  const auto row = [&](const char* name, double value, const char* unit) {
    std::snprintf(line, sizeof line, "  %-22s %24s  %s\n", name, text_number(value).c_str(), unit);
    out += line;
  };
  row("lean phi", turn.phi, "rad");
  row("steer delta", turn.delta, "rad");
  row("pitch theta_B", turn.theta_B, "rad");
  row("forward speed v", turn.v, "m/s");
  row("theta_R_dot", turn.theta_R_dot, "rad/s");
  row("theta_F_dot", turn.theta_F_dot, "rad/s");
  row("yaw rate psi_dot", turn.psi_dot, "rad/s");
  row("radius", turn.radius, "m (of the rear contact's circle)");
  row("steer torque T_delta", turn.T_delta, "N m");
  row("phi_ddot", turn.accelerations[0], "rad/s^2 (residual of the equations)");
  row("delta_ddot", turn.accelerations[1], "rad/s^2");
  row("theta_R_ddot", turn.accelerations[2], "rad/s^2");
  out += contact_forces_text(turn.contact_forces, "  ");
  if (speed_held) {
    row("drive torque T_thetaR", speed_held->T_thetaR, "N m (holds the speed)");
    out += "  eigenvalues [1/s] of the linearization about the turn, the speed held:\n";
  } else {
    out += "  eigenvalues [1/s] of the linearization about the turn:\n";
  }
  for (const std::complex<double>& lambda : speed_held ? speed_held->eigenvalues : turn.stability.eigenvalues)
    out += concat({"    ", complex_text(lambda), "\n"});
  if (!speed_held) {
    out += concat({"  family eigenvalue [1/s]: ", complex_text(turn.stability.family_eigenvalue), " (alignment ",
                   text_number(turn.stability.family_alignment), ")\n"});
  }
  const bool stable = speed_held ? speed_held->stable : turn.stability.stable;
  out += stable ? "  stable: yes (every eigenvalue has a negative real part)\n" : "  stable: no\n";
  if (!turn.on_the_ground) {
    out += "  on the ground: no (a normal force is negative: that wheel would lift; the model's contacts also pull)\n";
  }
  return out;
}

std::string search_text(const std::string& bicycle, const std::vector<Given>& given, const TurnSearch& search,
                        std::span<const SpeedHeldStability> speed_held) {
  std::string out = concat({"bicycle: ", bicycle, "\ngiven:"});
  for (std::size_t i = 0; i < given.size(); ++i)
    out += concat({i == 0 ? " " : ", ", given[i].name, " = ", text_number(*given[i].value), " ", given[i].unit});
  out += "\n";
  if (search.turns.empty()) return concat({out, search.no_turn_reason, "\n"});
  const std::string count = std::to_string(search.turns.size());
  for (std::size_t i = 0; i < search.turns.size(); ++i)
    out += concat({"steady turn ", std::to_string(i + 1), " of ", count, ":\n",
                   turn_text(search.turns[i], speed_held.empty() ? nullptr : &speed_held[i])});
  return out;
}

}  // namespace

HeldQuantity parse_held_quantity(const std::string& command, const std::string& text) {
  if (text == "torque") return HeldQuantity::steer_torque;
  if (text == "speed") return HeldQuantity::speed;
  throw UsageError(concat({command, " --held: '", text, "' is not one of torque, speed"}));
}

DifferentiationMethod parse_turn_method(const std::string& text) {
  if (text == "ad") return DifferentiationMethod::automatic;
  if (text == "fd") return DifferentiationMethod::finite_differences;
  throw UsageError("turn --method: '" + text + "' is not one of ad, fd");
}

CommandOutput turn_command(const TurnOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const WhippleModel model = nonlinear_model(bicycle);
  const std::vector<Given> given = given_quantities(options);
  const TurnRequest request{options.lean, options.steer, options.speed, options.steer_torque};
  const TurnSearch search = [&] {
    try {
      return find_turns(model, request, options.method);
    } catch (const TurnRequestError& error) {
      throw_usage_error("turn", error, kTurnOptionNames);
    } catch (const NoConfigurationError& error) {
      std::string options_given = "turn";
      for (const Given& g : given) options_given += concat({" ", g.option});
      throw UsageError(concat({options_given, ": ", error.what()}));
    } catch (const NonlinearModelError& error) {
      throw NonlinearModelError(concat({bicycle.name, ": ", error.what()}));
    }
  }();
  std::vector<SpeedHeldStability> speed_held;
  if (options.held == HeldQuantity::speed) {
    for (const SteadyTurn& turn : search.turns) speed_held.push_back(speed_held_stability(model, turn, options.method));
  }
  std::string out =
      options.format == OutputFormat::json
          ? output::to_json_text(output::turn_search_json(bicycle.name, options.method, request, search, speed_held))
          : search_text(bicycle.name, given, search, speed_held);
  if (options.animation.empty()) return CommandOutput(std::move(out));
  SimulateResult run = animate_turn(options, search);
  return CommandOutput(std::move(out), run.status, std::move(run.failure));
}

void add_turn_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<TurnOptions>();
  TurnOptions& turn = *options;
  auto* command = app.add_subcommand(
      "turn", "the steady turns of the nonlinear model fixed by two of lean, steer, speed, steer torque");
  add_bicycle_option(command, turn.bicycle, turn.accept_measured_inertia);
  const std::pair<const char*, std::optional<double>*> given[] = {{"--lean", &turn.lean},
                                                                  {"--steer", &turn.steer},
                                                                  {"--speed", &turn.speed},
                                                                  {"--steer-torque", &turn.steer_torque}};
  const char* units[] = {"lean phi [rad]", "steer delta [rad]", "forward speed v [m/s]", "steer torque T_delta [N m]"};
  for (std::size_t i = 0; i < std::size(given); ++i) {
    std::optional<double>* value = given[i].second;
    command
        ->add_option_function<double>(
            given[i].first, [value](double x) { *value = x; }, units[i])
        ->check(kFinite);
  }
  command->add_option_function<std::string>(
      "--method", [&turn](const std::string& text) { turn.method = parse_turn_method(text); },
      "the linearization about each turn: ad (automatic differentiation, default) or fd (central differences)");
  command->add_option_function<std::string>(
      "--held", [&turn](const std::string& text) { turn.held = parse_held_quantity("turn", text); },
      "what the rider holds while the stability is judged: torque (the steer torque, the speed free; default) or "
      "speed (the rear-wheel rate, by the drive torque T_thetaR the turn needs; four eigenvalues)");
  add_format_flags(command, turn.format, false);
  auto* animation = command->add_option(
      "--animation", turn.animation,
      "run `simulate` from a turn found (its lean, steer, speed and steer torque) and write the run as a 3D "
      "animation to FILE.html");
  command->add_option("--duration", turn.duration, "length of the --animation run [s]")
      ->check(kFinite)
      ->capture_default_str()
      ->needs(animation);
  command
      ->add_option_function<long>(
          "--turn", [&turn](long n) { turn.turn = n; },
          "the turn the --animation run starts from, 1-based as listed (needed when several are found)")
      ->needs(animation);
  command->footer(
      "Give two of --lean, --steer, --speed, --steer-torque, --lean or --steer among them. "
      "No turn is not an error: exit status 0 with the reason (with --animation: status 2, no turn to start "
      "from). With --animation, exit status 3 when the run's integrator failed.");
  command->callback([options, &chosen] { chosen.run = [options] { return turn_command(*options); }; });
}

}  // namespace whipple::app
