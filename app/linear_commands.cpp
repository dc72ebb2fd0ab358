#include "linear_commands.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>

#include "bicycle_loading.hpp"
#include "cli_options.hpp"
#include "eigen_comparison.hpp"
#include "figure_output.hpp"
#include "text_format.hpp"
#include "uncertainty_commands.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/csv.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/parameters_text.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/output/linear_json.hpp"

namespace whipple::app {
namespace {

// "0.684 m/s", or "absent" (no unit) where the bicycle has no such speed.
std::string speed_text(const std::optional<double>& x) { return x ? text_number(*x) + " m/s" : "absent"; }

std::string eigen_csv(const std::vector<EigenAnalysis>& sweep) {
  std::string out = "v [m/s]";
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    out += ",re" + n + " [1/s],im" + n + " [1/s],mode" + n;
  }
  out += "\n";
  for (const EigenAnalysis& analysis : sweep) {
    out += csv_number(analysis.v);
    for (const Eigenpair& pair : analysis.pairs) {
      // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on long operator+ chains.
      for (const std::string& cell :
           {csv_number(pair.value.real()), csv_number(pair.value.imag()), std::string(to_string(pair.mode))}) {
        out += ',';
        out += cell;
      }
    }
    out += "\n";
  }
  return out;
}

std::string eigen_text(const ParameterSet& bicycle, const std::vector<EigenAnalysis>& sweep) {
  std::string out = "bicycle: " + bicycle.name + "\neigenvalues [1/s] of (6.5), slots tracked across speeds\n";
  char line[160];
  std::snprintf(line, sizeof line, "%10s", "v [m/s]");
  out += line;
  for (int k = 1; k <= 4; ++k) {
    std::snprintf(line, sizeof line, "   %-44s", ("lambda" + std::to_string(k)).c_str());
    out += line;
  }
  out += "\n";
  for (const EigenAnalysis& analysis : sweep) {
    std::snprintf(line, sizeof line, "%10s", text_number(analysis.v).c_str());
    out += line;
    for (const Eigenpair& pair : analysis.pairs) {
      std::snprintf(line, sizeof line, "   %18.14f %+18.14fi %-9s", pair.value.real(), pair.value.imag(),
                    std::string(to_string(pair.mode)).c_str());
      out += line;
    }
    out += "\n";
  }
  return out;
}

// The bicycles of --bicycle B1,B2,...: Figure 3 of each in one figure with --figure, and
// each one's eigenvalues as text, or as JSON {"bicycles": [eigen's document...]} (one
// bicycle: its document).
std::string eigen_comparison_command(const EigenOptions& options, const std::vector<std::string>& specs) {
  std::vector<ParameterSet> bicycles;
  std::vector<std::vector<EigenAnalysis>> sweeps;
  for (const std::string& spec : specs) {
    bicycles.push_back(load_command_bicycle(spec, options.accept_measured_inertia));
    sweeps.push_back(eigen_sweep(linear_model(bicycles.back().values), options.speeds, bicycles.back().values.g));
  }
  std::vector<std::string> figures;
  if (!options.uncertainty.figure.empty())
    figures =
        draw_eigen_comparison(options.uncertainty.figure, bicycles, sweeps, find_python(options.uncertainty.python));
  if (options.format == OutputFormat::json) {
    output::Json document;
    if (bicycles.size() == 1) {
      document = output::eigen_json(bicycles.front().name, sweeps.front());
    } else {
      document = {{"bicycles", output::Json::array()}};
      for (std::size_t b = 0; b < bicycles.size(); ++b)
        document["bicycles"].push_back(output::eigen_json(bicycles[b].name, sweeps[b]));
    }
    if (!figures.empty()) document["figures"] = figures;
    return output::to_json_text(document);
  }
  std::string out;
  for (std::size_t b = 0; b < bicycles.size(); ++b) out += eigen_text(bicycles[b], sweeps[b]);
  return out + figures_text(figures);
}

}  // namespace

std::string params_command(const ParamsOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  std::ostringstream out;
  if (options.format == OutputFormat::json) {
    write_parameters_json(out, bicycle);
  } else {
    write_parameters_text(out, bicycle);
  }
  return out.str();
}

std::string matrices_command(const MatricesOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const LinearModel model = linear_model(bicycle.values);
  if (options.format == OutputFormat::json) {
    output::Json document = {{"bicycle", bicycle.name}};
    document.update(output::matrices_json(model));
    return output::to_json_text(document);
  }
  return "bicycle: " + bicycle.name + "\nM q'' + v C1 q' + [g K0 + v^2 K2] q = f   (5.3), q = (phi, delta)\n" +
         text_matrix("M [kg m^2]", model.M) + text_matrix("C1 [kg m]", model.C1) + text_matrix("K0 [kg m]", model.K0) +
         text_matrix("K2 [kg]", model.K2);
}

std::vector<std::string> bicycle_list(const std::string& text) {
  std::vector<std::string> specs;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    specs.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (specs.back().empty()) throw UsageError(concat({"--bicycle: '", text, "' has an empty entry"}));
    if (comma == std::string::npos) return specs;
    start = comma + 1;
  }
}

std::string eigen_command(const EigenOptions& options) {
  const std::vector<std::string> specs = bicycle_list(options.bicycle);
  if (specs.size() > 1 || (!options.uncertainty.figure.empty() && !options.uncertainty.requested()))
    return eigen_comparison_command(options, specs);
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  if (options.uncertainty.requested())
    return eigen_uncertainty_text(bicycle, options.speeds, options.uncertainty, options.format,
                                  options.accept_measured_inertia);
  const LinearModel model = linear_model(bicycle.values);
  const std::vector<EigenAnalysis> sweep = eigen_sweep(model, options.speeds, bicycle.values.g);
  switch (options.format) {
    case OutputFormat::json:
      return output::to_json_text(output::eigen_json(bicycle.name, sweep));
    case OutputFormat::csv:
      return eigen_csv(sweep);
    case OutputFormat::text:
      break;
  }
  return eigen_text(bicycle, sweep);
}

std::string speeds_command(const SpeedsOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  if (options.uncertainty.requested())
    return speeds_uncertainty_text(bicycle, options.uncertainty, options.format, options.accept_measured_inertia);
  const CriticalSpeeds speeds = critical_speeds(linear_model(bicycle.values), bicycle.values.g);
  const auto range = speeds.self_stable_range();
  if (options.format == OutputFormat::json) return output::to_json_text(output::speeds_json(bicycle.name, speeds));
  std::string out = "bicycle: " + bicycle.name + "\n";
  const std::optional<double>* values[] = {&speeds.v_d, &speeds.v_w, &speeds.v_c};
  for (int i = 0; i < 3; ++i)
    out += concat({kCriticalSpeedNames[i], " = ", speed_text(*values[i]), "   ", kCriticalSpeedMeanings[i], "\n"});
  out += "self-stable range: ";
  if (range) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    out += '(';
    out += text_number(range->first);
    out += ", ";
    out += text_number(range->second);
    out += ") m/s\n";
  } else {
    out += "absent\n";
  }
  return out;
}

void add_params_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<ParamsOptions>();
  auto* command = app.add_subcommand("params", "the validated parameters of a bicycle (text format or JSON)");
  add_bicycle_option(command, options->bicycle, options->accept_measured_inertia);
  add_format_flags(command, options->format, false);
  command->callback([options, &chosen] { chosen.run = [options] { return CommandOutput(params_command(*options)); }; });
}

void add_matrices_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<MatricesOptions>();
  auto* command = app.add_subcommand("matrices", "M, C1, K0, K2 of the linearized equations (5.3), from Appendix A");
  add_bicycle_option(command, options->bicycle, options->accept_measured_inertia);
  add_format_flags(command, options->format, false);
  command->callback(
      [options, &chosen] { chosen.run = [options] { return CommandOutput(matrices_command(*options)); }; });
}

void add_eigen_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<EigenOptions>();
  EigenOptions& eigen = *options;
  auto* command = app.add_subcommand("eigen", "eigenvalues and their modes at one speed or over a range of speeds");
  add_bicycle_option(command, eigen.bicycle, eigen.accept_measured_inertia);
  add_speed_options(command, eigen.speeds);
  add_format_flags(command, eigen.format, true);
  add_uncertainty_options(command, eigen.uncertainty, true);
  command->callback([options, &chosen] {
    if (options->speeds.empty()) throw CLI::ValidationError("eigen", "give --speed V or --speeds START:STOP:STEP");
    const std::size_t bicycles = bicycle_list(options->bicycle).size();
    if (bicycles > 1 && options->uncertainty.requested())
      throw CLI::ValidationError("eigen", "--uncertainty and --samples take one bicycle, not a list");
    if (bicycles > 1 && options->format == OutputFormat::csv)
      throw CLI::ValidationError("eigen", "--csv takes one bicycle, not a list");
    if (!options->uncertainty.figure.empty() && options->speeds.size() < 2)
      throw CLI::ValidationError("eigen",
                                 "--figure draws the eigenvalues against speed: give --speeds START:STOP:STEP");
    chosen.run = [options] { return CommandOutput(eigen_command(*options)); };
  });
}

void add_speeds_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<SpeedsOptions>();
  auto* command = app.add_subcommand("speeds", "the critical speeds v_d, v_w, v_c and the self-stable range");
  add_bicycle_option(command, options->bicycle, options->accept_measured_inertia);
  add_format_flags(command, options->format, false);
  add_uncertainty_options(command, options->uncertainty, false);
  command->callback([options, &chosen] { chosen.run = [options] { return CommandOutput(speeds_command(*options)); }; });
}

}  // namespace whipple::app
