#include "draw_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>

#include "bicycle_loading.hpp"
#include "bicycle_model.hpp"
#include "cli_options.hpp"
#include "scratch_directory.hpp"
#include "usage_error.hpp"
#include "whipple/animation/animation_data.hpp"
#include "whipple/animation/animation_page.hpp"
#include "whipple/animation/rest_run.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"

namespace whipple::app {
namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// The side view: plot_figures.py's "bicycle_side" on the page's data, in a scratch folder,
/// then the figure asked for moved to `output`.
void write_side_view(const std::string& output, const std::string& extension, const ParameterSet& bicycle,
                     const std::string& data, const std::filesystem::path& python) {
  check_output_folder(output);
  const ScratchDirectory scratch;
  write_file_atomically(scratch.path() / "bicycle.json", data);
  FigureSpec figure;
  figure.kind = "bicycle_side";
  figure.stem = "bicycle";
  figure.title = concat({bicycle.name, " at rest: side view"});
  figure.csv = {"bicycle.json"};
  figure.extensions = {extension};
  draw_figures(scratch.path(), {figure}, python);
  copy_file_atomically(scratch.path() / concat({"bicycle", extension}), output);
}

}  // namespace

std::string draw_command(const DrawOptions& options) {
  const std::string extension = lower_extension(options.output);
  if (extension != ".html" && extension != ".png" && extension != ".svg")
    throw UsageError(concat({"--output: ", options.output, ": the drawing is FILE.html, FILE.png or FILE.svg"}));
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  nonlinear_model(bicycle);  // refuses, naming the bicycle, what the model cannot represent
  const animation::PageOptions page{.ellipsoids = true, .at_rest = true};
  try {
    if (extension == ".html") {
      animation::write_animation_page(options.output, bicycle.name, bicycle.values, animation::rest_run(), page);
    } else {
      const std::string data = animation::animation_data(bicycle.name, bicycle.values, animation::rest_run(), page);
      write_side_view(options.output, extension, bicycle, data, find_python(options.python));
    }
  } catch (const OutputError&) {
    throw;  // names the path that cannot be written, or the Python that failed
  } catch (const InputError& error) {
    throw UsageError(concat({"--output: ", error.what()}));
  }
  return concat({"wrote ", options.output, "\n"});
}

void add_draw_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<DrawOptions>();
  auto* command = app.add_subcommand(
      "draw", "the bicycle at rest: mass centres, inertia ellipsoids, steer axis, trail and wheelbase");
  add_bicycle_option(command, options->bicycle, options->accept_measured_inertia);
  command
      ->add_option("--output", options->output,
                   "FILE.html (the animation page's 3D scene) or FILE.png, FILE.svg (a side view by matplotlib)")
      ->required();
  command->add_option("--python", options->python,
                      "the Python that draws a PNG or SVG (default: $WHIPPLE_PYTHON, else the first python3 on PATH "
                      "that imports matplotlib and numpy)");
  command->callback([options, &chosen] { chosen.run = [options] { return CommandOutput(draw_command(*options)); }; });
}

}  // namespace whipple::app
