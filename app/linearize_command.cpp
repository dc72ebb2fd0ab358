#include "linearize_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <utility>

#include "bicycle_loading.hpp"
#include "cli_options.hpp"
#include "speed_list.hpp"
#include "text_format.hpp"
#include "usage_error.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/linear_json.hpp"
#include "whipple/output/nonlinear_json.hpp"
#include "whipple/validation/linearization_check.hpp"

namespace whipple::app {
namespace {

std::string method_text(const char* title, const validation::LinearizationCheck& check) {
  const NumericalLinearization& n = check.numerical;
  const validation::LinearizationDigits& d = check.digits;
  std::string out = title;
  out += "\n";
  out += text_matrix("M [kg m^2]", n.fit.M) + text_matrix("C1 [kg m]", n.fit.C1) + text_matrix("K0 [kg m]", n.fit.K0) +
         text_matrix("K2 [kg]", n.fit.K2);
  out += "digits agreeing with Appendix A (least over the entries; eigenvalues over the speeds):\n";
  for (const auto& [name, digits] : {std::pair{"M", d.M}, std::pair{"C1", d.C1}, std::pair{"K0", d.K0},
                                     std::pair{"K2", d.K2}, std::pair{"eigenvalues", d.eigenvalues}}) {
    char line[64];
    std::snprintf(line, sizeof line, "  %-12s %4.1f\n", name, digits);
    out += line;
  }
  out += "fit residual (relative): ";
  out += text_number(n.fit.relative_residual);
  out += "\nlargest coupling to the ignorable coordinates and v: ";
  out += text_number(n.max_coupling_to_ignorable);
  out += "\n";
  return out;
}

/// check_linearization, with the bicycle named in the message of a model it cannot build.
validation::LinearizationCheck checked(const ParameterSet& bicycle, const std::vector<double>& speeds,
                                       DifferentiationMethod method) {
  try {
    return validation::check_linearization(bicycle.values, speeds, method);
  } catch (const NonlinearModelError& error) {
    std::string message = bicycle.name;
    message += ": ";
    message += error.what();
    throw UsageError(message);
  }
}

}  // namespace

LinearizeMethod parse_linearize_method(const std::string& text) {
  if (text == "fd") return LinearizeMethod::fd;
  if (text == "ad") return LinearizeMethod::ad;
  if (text == "both") return LinearizeMethod::both;
  throw UsageError("--method: '" + text + "' is not one of fd, ad, both");
}

std::string linearize_command(const LinearizeOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  if (std::none_of(options.speeds.begin(), options.speeds.end(), [](double v) { return v != 0.0; })) {
    throw UsageError("--speeds: give at least one nonzero speed (C1 and K2 multiply v and v^2)");
  }
  std::vector<std::pair<const char*, DifferentiationMethod>> methods;
  if (options.method != LinearizeMethod::fd) methods.emplace_back("ad", DifferentiationMethod::automatic);
  if (options.method != LinearizeMethod::ad) methods.emplace_back("fd", DifferentiationMethod::finite_differences);

  output::Json methods_json = output::Json::object();
  const LinearModel analytic = linear_model(bicycle.values);
  std::string text =
      "bicycle: " + bicycle.name +
      "\nnumerical linearization of the nonlinear model about upright straight running, (5.3) "
      "fitted over the speeds and two values of g\n" +
      text_matrix("Appendix A: M [kg m^2]", analytic.M) + text_matrix("Appendix A: C1 [kg m]", analytic.C1) +
      text_matrix("Appendix A: K0 [kg m]", analytic.K0) + text_matrix("Appendix A: K2 [kg]", analytic.K2);
  for (const auto& [key, method] : methods) {
    const validation::LinearizationCheck check = checked(bicycle, options.speeds, method);
    methods_json[key] = output::linearization_json(check);
    text +=
        method_text(method == DifferentiationMethod::automatic ? "automatic differentiation (ceres::Jet):"
                                                               : "central differences with Richardson extrapolation:",
                    check);
  }
  if (options.format != OutputFormat::json) return text;
  return output::to_json_text({{"bicycle", bicycle.name},
                               {"speeds", options.speeds},
                               {"analytic", output::matrices_json(analytic)},
                               {"methods", methods_json}});
}

void add_linearize_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<LinearizeOptions>();
  LinearizeOptions& linearize = *options;
  auto* command = app.add_subcommand(
      "linearize", "the nonlinear model linearized numerically (fd, ad) and checked against Appendix A");
  add_bicycle_option(command, linearize.bicycle, linearize.accept_measured_inertia);
  command->add_option_function<std::string>(
      "--speeds", [&linearize](const std::string& text) { linearize.speeds = parse_speed_list(text); },
      "V1,V2,... [m/s] (default 0,1,...,10; one at least nonzero)");
  command->add_option_function<std::string>(
      "--method", [&linearize](const std::string& text) { linearize.method = parse_linearize_method(text); },
      "fd (central differences), ad (automatic differentiation) or both (default)");
  add_format_flags(command, linearize.format, false);
  command->callback(
      [options, &chosen] { chosen.run = [options] { return CommandOutput(linearize_command(*options)); }; });
}

}  // namespace whipple::app
