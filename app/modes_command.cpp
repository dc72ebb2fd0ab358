#include "modes_command.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <memory>

#include "bicycle_loading.hpp"
#include "cli_options.hpp"
#include "figure_output.hpp"
#include "text_format.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/csv.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/mode_shape.hpp"
#include "whipple/output/modes_json.hpp"

namespace whipple::app {
namespace {

std::string modes_csv(const std::vector<EigenAnalysis>& sweep) {
  std::string out = "v [m/s]";
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    out += concat({",re", n, " [1/s],im", n, " [1/s],mode", n, ",delta re", n, " [rad/rad],delta im", n,
                   " [rad/rad],steer magnitude", n, " [rad/rad],steer phase", n, " [deg]"});
  }
  out += "\n";
  for (const EigenAnalysis& analysis : sweep) {
    out += csv_number(analysis.v);
    for (const ModeShape& s : mode_shapes(analysis))
      out += concat({",", csv_number(s.value.real()), ",", csv_number(s.value.imag()), ",", to_string(s.mode), ",",
                     csv_number(s.steer.real()), ",", csv_number(s.steer.imag()), ",", csv_number(s.steer_magnitude),
                     ",", csv_number(s.steer_phase_deg)});
    out += "\n";
  }
  return out;
}

std::string modes_text(const std::string& bicycle, const std::vector<EigenAnalysis>& sweep) {
  std::string out = concat({"bicycle: ", bicycle,
                            "\nmode shapes of (5.3): eigenvectors (phi, delta) scaled to phi = 1, steer relative to "
                            "lean\n"});
  char line[200];
  for (const EigenAnalysis& analysis : sweep) {
    out += concat({"v = ", text_number(analysis.v), " m/s\n"});
    std::snprintf(line, sizeof line, "  %-9s   %-42s   %-42s   %-18s   %s\n", "mode", "eigenvalue [1/s]",
                  "delta / phi [rad/rad]", "|delta / phi|", "phase [deg]");
    out += line;
    for (const ModeShape& s : mode_shapes(analysis)) {
      std::snprintf(line, sizeof line, "  %-9s   %18.14f %+18.14fi   %18.14f %+18.14fi   %18.14f   %+.12f\n",
                    std::string(to_string(s.mode)).c_str(), s.value.real(), s.value.imag(), s.steer.real(),
                    s.steer.imag(), s.steer_magnitude, s.steer_phase_deg);
      out += line;
    }
  }
  return out;
}

// One row per slot: the mode's code (0 weave, 1 capsize, 2 castering, as Figure 3's table),
// the eigenvalue, the steer phasor delta / phi.
std::vector<std::string> draw_phasor_figure(const ModesOptions& options, const std::string& bicycle,
                                            const EigenAnalysis& analysis) {
  const std::filesystem::path python = find_python(options.python);
  const std::filesystem::path directory(options.figure);
  create_figure_directory(directory, "modes --figure");
  CsvTable table;
  table.header = {"slot", "mode", "re [1/s]", "im [1/s]", "delta re [rad/rad]", "delta im [rad/rad]"};
  int slot = 1;
  for (const ModeShape& s : mode_shapes(analysis))
    table.rows.push_back({static_cast<double>(slot++), static_cast<double>(static_cast<int>(s.mode)), s.value.real(),
                          s.value.imag(), s.steer.real(), s.steer.imag()});
  const std::string stem = "mode_shapes";
  write_csv(directory / (stem + ".csv"), table);
  const FigureSpec figure{"phasors",
                          stem,
                          concat({bicycle, ": mode shapes at v = ", text_number(analysis.v), " m/s"}),
                          {stem + ".csv"},
                          ""};
  return draw_figures_into(directory, {figure}, python);
}

}  // namespace

std::string modes_command(const ModesOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const std::vector<EigenAnalysis> sweep = eigen_sweep(linear_model(bicycle.values), options.speeds, bicycle.values.g);
  std::vector<std::string> figures;
  if (!options.figure.empty()) figures = draw_phasor_figure(options, bicycle.name, sweep.front());
  switch (options.format) {
    case OutputFormat::json: {
      output::Json document = output::modes_json(bicycle.name, sweep);
      if (!options.figure.empty()) document["figures"] = figures;
      return output::to_json_text(document);
    }
    case OutputFormat::csv:
      return modes_csv(sweep);
    case OutputFormat::text:
      break;
  }
  return modes_text(bicycle.name, sweep) + figures_text(figures);
}

void add_modes_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<ModesOptions>();
  ModesOptions& modes = *options;
  auto* command = app.add_subcommand("modes", "the mode shapes: eigenvectors scaled to lean 1, steer against lean");
  add_bicycle_option(command, modes.bicycle, modes.accept_measured_inertia);
  auto* speed = add_speed_options(command, modes.speeds);
  add_format_flags(command, modes.format, true);
  add_figure_option(command, modes.figure, modes.python,
                    "draw the mode shapes at --speed as phasors into DIR (PNG and SVG, with the CSV)")
      ->needs(speed);
  command->callback([options, &chosen] {
    if (options->speeds.empty()) throw CLI::ValidationError("modes", "give --speed V or --speeds START:STOP:STEP");
    chosen.run = [options] { return CommandOutput(modes_command(*options)); };
  });
}

}  // namespace whipple::app
