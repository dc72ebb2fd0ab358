#include "eom_command.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <cstdio>
#include <memory>
#include <string_view>

#include "bicycle_loading.hpp"
#include "bicycle_model.hpp"
#include "cli_options.hpp"
#include "contact_forces_output.hpp"
#include "speed_list.hpp"
#include "text_format.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/nonlinear/coordinates.hpp"
#include "whipple/nonlinear/eom.hpp"
#include "whipple/nonlinear/model.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/nonlinear_json.hpp"

namespace whipple::app {
namespace {

/// "a,b,c" with exactly names.size() finite numbers; an error names the option and the value.
template <std::size_t N>
Eigen::Matrix<double, static_cast<int>(N), 1> parse_values(std::string_view text, std::string_view option,
                                                           const std::array<std::string_view, N>& names) {
  Eigen::Matrix<double, static_cast<int>(N), 1> values;
  std::size_t count = 0;
  for (std::size_t start = 0; start <= text.size(); ++count) {
    std::size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    if (count < N) {
      std::string what(option);
      what += ' ';
      what += names[count];
      values[static_cast<int>(count)] = parse_number(text.substr(start, end - start), what);
    }
    start = end + 1;
  }
  if (count != N) {
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
    std::string message(option);
    message += ": expected ";
    message += std::to_string(N);
    message += " comma-separated values (";
    for (std::size_t i = 0; i < N; ++i) {
      if (i > 0) message += ',';
      message += names[i];
    }
    message += "), got ";
    message += std::to_string(count);
    throw UsageError(message);
  }
  return values;
}

std::string eom_text(const std::string& bicycle, const EquationsOfMotion<double>& eom) {
  std::string out = "bicycle: ";
  out += bicycle;
  out += "\ntheta_B = ";
  out += text_number(eom.theta_B);
  out += " rad\n";
  char line[160];
  std::snprintf(line, sizeof line, "%-9s %24s %24s\n", "", "rate", "acceleration");
  out += line;
  for (int i = 0; i < kCoordinateCount; ++i) {
    std::snprintf(line, sizeof line, "%-9s %24s %24s\n", std::string(kCoordinateNames[i]).c_str(),
                  text_number(eom.u[i]).c_str(), text_number(eom.u_dot[i]).c_str());
    out += line;
  }
  out += contact_forces_text(eom.contact_forces);
  out += "units: rates m/s (x_P, y_P) and rad/s, accelerations m/s^2 and rad/s^2\n";
  return out;
}

}  // namespace

std::string eom_command(const EomOptions& options) {
  const EomCoordinates<double> coordinates = parse_values(options.coordinates, "--coordinates", kEomCoordinateNames);
  const EomSpeeds<double> speeds = parse_values(options.speeds, "--speeds", kEomSpeedNames);
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const WhippleModel model = nonlinear_model(bicycle);
  const EquationsOfMotion<double> eom = [&] {
    try {
      return equations_of_motion(model, coordinates, speeds);
    } catch (const NoConfigurationError& error) {
      throw NoConfigurationError(std::string("--coordinates: ") + error.what());
    } catch (const NonlinearModelError& error) {  // a mass matrix singular on the allowed motions
      throw NonlinearModelError(concat({bicycle.name, ": ", error.what()}));
    }
  }();
  if (options.format != OutputFormat::json) return eom_text(bicycle.name, eom);
  return output::to_json_text(output::eom_json(eom));
}

void add_eom_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<EomOptions>();
  auto* command = app.add_subcommand(
      "eom", "the nonlinear equations of motion at one state: pitch, rates, accelerations, contact forces");
  add_bicycle_option(command, options->bicycle, options->accept_measured_inertia);
  command
      ->add_option("--coordinates", options->coordinates,
                   "x_P,y_P,psi,phi,delta,theta_R,theta_F [m, m, rad, rad, rad, rad, rad]")
      ->required();
  command
      ->add_option("--speeds", options->speeds,
                   "phi_dot,delta_dot,theta_R_dot [rad/s] (forward: theta_R_dot = -v / rR)")
      ->required();
  add_format_flags(command, options->format, false);
  command->callback([options, &chosen] { chosen.run = [options] { return CommandOutput(eom_command(*options)); }; });
}

}  // namespace whipple::app
