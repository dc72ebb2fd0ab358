#include "linear_commands.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>

#include "bicycle_loading.hpp"
#include "cli_options.hpp"
#include "speed_list.hpp"
#include "text_format.hpp"
#include "uncertainty_commands.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/csv.hpp"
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

std::string eigen_command(const EigenOptions& options) {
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
  auto* speed = command
                    ->add_option_function<double>(
                        "--speed", [&eigen](double v) { eigen.speeds = {v}; }, "forward speed v [m/s]")
                    ->check(kFinite);
  auto* speeds = command->add_option_function<std::string>(
      "--speeds", [&eigen](const std::string& text) { eigen.speeds = parse_speed_range(text); },
      "START:STOP:STEP [m/s]");
  speed->excludes(speeds);
  add_format_flags(command, eigen.format, true);
  add_uncertainty_options(command, eigen.uncertainty, true);
  command->callback([options, &chosen] {
    if (options->speeds.empty()) throw CLI::ValidationError("eigen", "give --speed V or --speeds START:STOP:STEP");
    if (!options->uncertainty.figure.empty() && !options->uncertainty.requested())
      throw CLI::ValidationError("eigen", "--figure draws the uncertainty bands: give --uncertainty or --samples N");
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
