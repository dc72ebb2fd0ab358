#include "simulate_inputs.hpp"

#include <array>
#include <optional>
#include <utility>

#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/simulation/input_table.hpp"

namespace whipple::app {

SimulateInputs simulate_inputs(const SimulateOptions& options) {
  // By InputColumn: the option giving each torque as a constant (T_thetaR comes from a table only).
  const std::array<std::pair<const char*, std::optional<double>>, kInputColumnCount> constants = {
      {{"--lean-torque", options.lean_torque}, {"--steer-torque", options.steer_torque}, {nullptr, std::nullopt}}};
  std::optional<InputTable> table;
  if (!options.inputs.empty()) table = read_input_table(options.inputs);

  std::array<InputFunction, kInputColumnCount> functions;
  std::string given;  // "T_phi = 0.1 N m, T_delta from FILE, ..."
  for (int c = 0; c < kInputColumnCount; ++c) {
    const auto column = static_cast<InputColumn>(c);
    const std::string_view name = kInputColumnNames[c];
    const auto& [option, constant] = constants[c];
    const bool from_table = table && table->has(column);
    if (!given.empty() && (constant || from_table)) given += ", ";
    if (from_table) {
      if (constant)
        throw UsageError(concat({option, " and --inputs both give ", name, " (", options.inputs, " has a ", name,
                                 " column): give each torque once"}));
      functions[c] = interpolated_input(*table, column);
      given += concat({name, " from ", options.inputs});
    } else if (constant) {
      const double value = *constant;
      functions[c] = [value](double, const Vector8<double>&, const Vector8<double>&) { return value; };
      given += concat({name, " = ", format_short(value), " N m"});
    }
  }
  // A table always has T_delta, so only T_phi, named first, can be a constant beside it: this
  // follows the table's own columns.
  if (table)
    given += concat({" (", std::to_string(table->t.size()), " rows to t = ", format_short(table->t.back()),
                     " s, linear between rows, the last held after)"});
  return {functions[kTPhi], functions[kTDelta], functions[kTThetaR],
          given.empty() ? std::string() : concat({"inputs: ", given, "\n"})};
}

}  // namespace whipple::app
