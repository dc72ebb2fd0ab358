#include "turns_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <system_error>
#include <utility>

#include "bicycle_loading.hpp"
#include "bicycle_model.hpp"
#include "cli_options.hpp"
#include "speed_list.hpp"
#include "stability_map_command.hpp"
#include "text_format.hpp"
#include "turn_command.hpp"
#include "turn_figures.hpp"
#include "turn_output.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/json_text.hpp"
#include "whipple/output/turn_families_json.hpp"
#include "whipple/turns/turn_families.hpp"

namespace whipple::app {
namespace {

using output::Json;

/// The options by the library's names of the fields they set (FamilyOptions::validate).
constexpr OptionName kFamilyOptionNames[] = {{"speed", "--speed"}, {"step", "--step"}, {"max_speed", "--max-speed"}};

/// What varies along a family besides the angles, for people: the speed of hands-free turns,
/// the steer torque of turns at one speed (its key in the document: output::varying_key).
struct Varying {
  const char* name;
  const char* unit;
};

Varying varying_of(const FamilyOptions& options) {
  return options.speed ? Varying{"steer torque T_delta", "N m"} : Varying{"speed v", "m/s"};
}

/// A {min, max} range of the document (output/turn_families_json.hpp) as text.
std::string range_text(const Json& range, const char* unit) {
  return concat({text_number(range["min"].get<double>()), " to ", text_number(range["max"].get<double>()), " ", unit});
}

/// The document of the families (output::turn_families_json) for people.
std::string families_text(const FamilyOptions& family_options, const Json& document) {
  const Varying varying = varying_of(family_options);
  const char* key = output::varying_key(family_options);
  const Json& families = document["families"];
  std::string out = concat({"bicycle: ", document["bicycle"].get<std::string>(), "\n"});
  out += family_options.speed
             ? concat({"steady turns at forward speed v = ", text_number(*family_options.speed), " m/s"})
             : concat({"hands-free steady turns (steer torque 0) up to v = ", text_number(family_options.max_speed),
                       " m/s"});
  out += concat({", ", text_number(family_options.step), " rad between points\n"});
  out += families.empty()       ? std::string("no family of turns found\n")
         : families.size() == 1 ? std::string("1 family\n")
                                : concat({std::to_string(families.size()), " families\n"});
  for (const Json& family : families) {
    out += concat({"family ", std::to_string(family["family"].get<std::size_t>()), ": ",
                   std::to_string(family["points"].get<std::size_t>()), " points\n"});
    const auto row = [&](const char* name, const char* field, const char* unit) {
      char label[32];
      std::snprintf(label, sizeof label, "  %-22s", name);
      out += concat({label, range_text(family[field], unit), "\n"});
    };
    row("lean phi", "phi", "rad");
    row("steer delta", "delta", "rad");
    row(varying.name, key, varying.unit);
    const Json& parts = family["stable_parts"];
    out += concat({"  stable parts: ", parts.empty() ? "none" : std::to_string(parts.size()), "\n"});
    for (const Json& part : parts) {
      out += concat({"    lean ", range_text(part["phi"], "rad"), ", ", key, " ", range_text(part[key], varying.unit),
                     " (", std::to_string(part["points"].get<std::size_t>()), " points)\n"});
    }
  }
  const Json& figures = document["figures"];
  if (!figures.empty()) {
    out += "figures:";
    for (const Json& figure : figures) out += concat({" ", figure.get<std::string>()});
    out += "\n";
  }
  return out;
}

/// Every point: the family (from 1), the turn, its eigenvalues and its stability (0 or 1).
CsvTable families_csv(const std::vector<TurnFamily>& families) {
  CsvTable table{{"family", "phi [rad]", "delta [rad]", "theta_B [rad]", "v [m/s]", "T_delta [N m]", "radius [m]",
                  "psi_dot [rad/s]"},
                 {}};
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    table.header.push_back(concat({"re", n, " [1/s]"}));
    table.header.push_back(concat({"im", n, " [1/s]"}));
  }
  table.header.push_back("family_re [1/s]");
  table.header.push_back("stable");
  table.header.push_back("on_the_ground");
  for (std::size_t k = 0; k < families.size(); ++k) {
    for (const SteadyTurn& t : families[k].turns) {
      std::vector<double> row = {double(k + 1), t.phi, t.delta, t.theta_B, t.v, t.T_delta, t.radius, t.psi_dot};
      for (const std::complex<double>& lambda : t.stability.eigenvalues) {
        row.push_back(lambda.real());
        row.push_back(lambda.imag());
      }
      row.push_back(t.stability.family_eigenvalue.real());
      row.push_back(t.stability.stable ? 1.0 : 0.0);
      row.push_back(t.on_the_ground ? 1.0 : 0.0);
      table.rows.push_back(std::move(row));
    }
  }
  return table;
}

FamilyOptions family_options(const TurnsOptions& options) {
  if (options.hands_free == options.speed.has_value())
    throw UsageError("turns: give exactly one of --hands-free and --speed V");
  if (options.speed && options.max_speed)
    throw UsageError("turns --max-speed: limits the speed of hands-free turns; at --speed V every turn has speed V");
  if (options.lean || options.held != HeldQuantity::steer_torque)
    throw UsageError(concat({"turns ", options.lean ? "--lean" : "--held", ": belongs to --stability-map"}));
  FamilyOptions family;
  if (options.speed) family.speed = app::parse_number(*options.speed, "turns --speed");
  if (options.step) family.step = *options.step;
  if (options.max_speed) family.max_speed = *options.max_speed;
  try {
    family.validate();
  } catch (const TurnRequestError& error) {
    throw_usage_error("turns", error, kFamilyOptionNames);
  }
  return family;
}

}  // namespace

std::string turns_command(const TurnsOptions& options) {
  if (options.stability_map) return stability_map_command(options);
  const FamilyOptions family = family_options(options);
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const WhippleModel model = nonlinear_model(bicycle);
  // Found before the tracing, so that a missing Python fails at once.
  const std::filesystem::path python = options.figures.empty() ? std::filesystem::path() : find_python(options.python);
  const std::vector<TurnFamily> families = [&] {
    try {
      return trace_turn_families(model, family);
    } catch (const NonlinearModelError& error) {  // a mass matrix singular on the allowed motions
      throw NonlinearModelError(concat({bicycle.name, ": ", error.what()}));
    }
  }();
  if (!options.csv.empty()) write_csv(options.csv, families_csv(families));
  std::vector<std::string> figures;
  if (!options.figures.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.figures, error);
    if (error) throw OutputError(concat({"turns --figures: cannot create ", options.figures, ": ", error.message()}));
    figures = draw_turn_figures(options.figures, families, family.speed, bicycle.name, python);
  }
  const Json document = output::turn_families_json(bicycle.name, family, families, figures);
  return options.format == OutputFormat::json ? output::to_json_text(document) : families_text(family, document);
}

void add_turns_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<TurnsOptions>();
  TurnsOptions& turns = *options;
  auto* command =
      app.add_subcommand("turns", "the families of steady turns, hands-free or at one speed, and their stable parts");
  add_bicycle_option(command, turns.bicycle, turns.accept_measured_inertia);
  command->add_flag("--hands-free", turns.hands_free, "the turns without steer torque, each at the speed it needs");
  command->add_option_function<std::string>(
      "--speed", [&turns](const std::string& v) { turns.speed = v; },
      "V: the turns at forward speed v [m/s], each with the torque it needs; with --stability-map A:B:S, the "
      "map's speeds [m/s] (default 1:10:0.25)");
  command->add_flag("--stability-map", turns.stability_map,
                    "where the turns continuing upright straight running are stable, over speed and lean, with the "
                    "boundaries traced, where they meet, and the largest stable lean");
  command->add_option_function<std::string>(
      "--held", [&turns](const std::string& text) { turns.held = parse_held_quantity("turns", text); },
      "with --stability-map: torque (the steer torque held, the speed free; default) or speed (the rear-wheel rate "
      "held by the drive torque)");
  command->add_option_function<std::string>(
      "--lean", [&turns](const std::string& text) { turns.lean = text; },
      "with --stability-map, A:B:S: the map's leans [rad] (default 0:0.6:0.02)");
  command
      ->add_option_function<double>(
          "--step", [&turns](double h) { turns.step = h; },
          "between a family's points in the lean-steer plane [rad] (default 0.01)")
      ->check(kFinite);
  command
      ->add_option_function<double>(
          "--max-speed", [&turns](double v) { turns.max_speed = v; },
          "hands-free turns faster than this are left out [m/s] (default 20)")
      ->check(kFinite);
  command->add_option("--csv", turns.csv, "write every point to FILE (CSV, header with units)");
  command->add_option("--figures,--figure", turns.figures,
                      "draw the families or the map into DIR (PNG and SVG, with the CSV behind them)");
  command->add_option("--python", turns.python, "the Python that draws the figures (as for validate)");
  add_format_flags(command, turns.format, false);
  command->footer("Give exactly one of --hands-free, --speed V and --stability-map.");
  command->callback([options, &chosen] { chosen.run = [options] { return CommandOutput(turns_command(*options)); }; });
}

}  // namespace whipple::app
