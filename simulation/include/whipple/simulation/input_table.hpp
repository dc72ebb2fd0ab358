// Applied torques given as samples in time (a CSV table: `whipple simulate --inputs`), and the
// input function that interpolates one of its columns for SimulationOptions.
//
// The table's text: a header row, then one row per time, fields separated by commas.
//   t [s],T_delta [N m],T_phi [N m]
//   0,0,0
//   0.5,1.5,0
// The header names t first, then T_delta and, if wanted, T_phi and T_thetaR, in any order; a
// name may carry its unit in brackets as whipple's own CSV headers do (t [s], T_delta [N m]),
// and no other unit. t is strictly increasing and its first value is 0 or less, so the table
// covers the start of a run. Every field is a finite number in the syntax of
// whipple::parse_number (that of parameter files); spaces and tabs around a field and a '\r'
// before the line's end are ignored, and so are blank lines.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "whipple/common/error.hpp"
#include "whipple/simulation/simulation_options.hpp"

namespace whipple {

/// The torques a table can give, in the order of SimulationOptions and GeneralizedInputs.
enum InputColumn : int {
  kTPhi = 0,     ///< T_phi: lean torque [N m]
  kTDelta = 1,   ///< T_delta: steer torque [N m]
  kTThetaR = 2,  ///< T_thetaR: rear drive torque [N m]
};

inline constexpr int kInputColumnCount = 3;

/// The columns' names in a table's header (and in whipple's outputs), indexed by InputColumn.
inline constexpr std::array<std::string_view, kInputColumnCount> kInputColumnNames = {"T_phi", "T_delta", "T_thetaR"};

/// A table that breaks a rule. what() is "<source>: line <n>: <rule>", one line; without the
/// line for what concerns the whole file (empty, unreadable).
class InputTableError : public InputError {
 public:
  using InputError::InputError;
};

/// The largest table text read: far more than a table needs (a million rows of four numbers
/// with every digit are about 75 MB), a bound on the memory a wrong file can take.
inline constexpr std::size_t kMaxInputTableBytes = std::size_t{1} << 28;

/// A table of torques against time.
struct InputTable {
  std::vector<double> t;  ///< the times [s]: strictly increasing, the first 0 or less
  /// By InputColumn: one value per time [N m], or empty for a column the table does not have.
  std::array<std::vector<double>, kInputColumnCount> values;

  /// Whether the table has `column`.
  bool has(InputColumn column) const { return !values[column].empty(); }
};

/// The table in `text` (see the header comment for its form); `source` names it in messages.
/// @throws InputTableError naming source and line: an empty text; a header column that is
///   unknown, repeated, nameless or with another unit; a first column other than t; no T_delta;
///   no row after the header; a row with another number of fields than the header; a field
///   that is not a finite number; a first t above 0; a t not greater than the previous row's.
InputTable parse_input_table(std::string_view text, const std::string& source);

/// The table in the file at `path`, named in messages as path.string().
/// @throws InputTableError for a file that cannot be read, one larger than
///   kMaxInputTableBytes, or any rule of parse_input_table.
InputTable read_input_table(const std::filesystem::path& path);

/// `column` of `table` as an input of time alone: linear between rows, exact at each row,
/// the first row's value before the first time and the last row's after the last time (a
/// table that ends before the run holds its last torques). The function shares the samples
/// (copies of it are cheap) and never throws.
/// @throws InputTableError if the table lacks the column, has not one value per time, a time
///   or value that is not finite, or times that are not strictly increasing.
InputFunction interpolated_input(const InputTable& table, InputColumn column);

}  // namespace whipple
