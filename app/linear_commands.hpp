// The subcommands of the linearized model: params, matrices, eigen, speeds. Each returns the
// whole text for stdout, so that nothing is half-printed when an error stops it.
#pragma once

#include <string>
#include <vector>

namespace whipple::app {

/// Output form shared by the commands.
enum class OutputFormat { text, json, csv };

struct ParamsOptions {
  std::string bicycle{"benchmark"};  ///< built-in name or parameter file path
  OutputFormat format{OutputFormat::text};
};

struct MatricesOptions {
  std::string bicycle{"benchmark"};  ///< built-in name or parameter file path
  OutputFormat format{OutputFormat::text};
};

struct EigenOptions {
  std::string bicycle{"benchmark"};  ///< built-in name or parameter file path
  std::vector<double> speeds;        ///< forward speeds v [m/s], in order
  OutputFormat format{OutputFormat::text};
};

struct SpeedsOptions {
  std::string bicycle{"benchmark"};  ///< built-in name or parameter file path
  OutputFormat format{OutputFormat::text};
};

/// @throws ParameterError for a bicycle that cannot be loaded.
std::string params_command(const ParamsOptions& options);
/// @throws ParameterError for a bicycle that cannot be loaded.
std::string matrices_command(const MatricesOptions& options);
/// @throws ParameterError for a bicycle that cannot be loaded.
std::string eigen_command(const EigenOptions& options);
/// @throws ParameterError for a bicycle that cannot be loaded.
std::string speeds_command(const SpeedsOptions& options);

}  // namespace whipple::app
