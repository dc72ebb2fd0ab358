// The subcommands of the linearized model: params, matrices, eigen, speeds, and their
// registration on the command line. Each returns the whole text for stdout, so that nothing
// is half-printed when an error stops it.
#pragma once

#include <string>
#include <vector>

#include "uncertainty_options.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace whipple::app {

struct ChosenCommand;  // app/cli_options.hpp

/// Output form shared by the commands.
enum class OutputFormat { text, json, csv };

struct ParamsOptions {
  std::string bicycle{"benchmark"};     ///< built-in name or parameter file path
  bool accept_measured_inertia{false};  ///< ValidationOptions::accept_measured_inertia
  OutputFormat format{OutputFormat::text};
};

struct MatricesOptions {
  std::string bicycle{"benchmark"};     ///< built-in name or parameter file path
  bool accept_measured_inertia{false};  ///< ValidationOptions::accept_measured_inertia
  OutputFormat format{OutputFormat::text};
};

struct EigenOptions {
  std::string bicycle{"benchmark"};     ///< built-in name or parameter file path, or B1,B2,...
  bool accept_measured_inertia{false};  ///< ValidationOptions::accept_measured_inertia
  std::vector<double> speeds;           ///< forward speeds v [m/s], in order
  OutputFormat format{OutputFormat::text};
  UncertaintyOptions uncertainty;  ///< --uncertainty, --samples, --figure
};

struct SpeedsOptions {
  std::string bicycle{"benchmark"};     ///< built-in name or parameter file path
  bool accept_measured_inertia{false};  ///< ValidationOptions::accept_measured_inertia
  OutputFormat format{OutputFormat::text};
  UncertaintyOptions uncertainty;  ///< --uncertainty, --samples (no figure)
};

/// @throws ParameterError for a bicycle that cannot be loaded.
std::string params_command(const ParamsOptions& options);
/// @throws ParameterError for a bicycle that cannot be loaded.
std::string matrices_command(const MatricesOptions& options);
/// "B1,B2,..." of --bicycle -> the bicycles (one without a comma).
/// @throws UsageError for an empty entry.
std::vector<std::string> bicycle_list(const std::string& text);

/// Several bicycles (or --figure without uncertainties): Figure 3 of each in one figure.
/// @throws ParameterError for a bicycle that cannot be loaded; as eigen_uncertainty_text;
///   OutputError when a figure cannot be drawn.
std::string eigen_command(const EigenOptions& options);
/// @throws ParameterError for a bicycle that cannot be loaded; as speeds_uncertainty_text.
std::string speeds_command(const SpeedsOptions& options);

/// `whipple params`, `matrices`, `eigen` and `speeds` registered on `app`, their options
/// read into the commands' options; the callback of the one given leaves its work in `chosen`.
void add_params_command(CLI::App& app, ChosenCommand& chosen);
void add_matrices_command(CLI::App& app, ChosenCommand& chosen);
void add_eigen_command(CLI::App& app, ChosenCommand& chosen);
void add_speeds_command(CLI::App& app, ChosenCommand& chosen);

}  // namespace whipple::app
