// The text of an input table: its header, its rows and their rules (input_table.hpp).
#include "whipple/simulation/input_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <string>

#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_file.hpp"

namespace whipple {

namespace {

/// The header's first column, the time, and the units a header may give.
constexpr std::string_view kTimeName = "t";
constexpr std::string_view kTimeUnit = "s";
constexpr std::string_view kTorqueUnit = "N m";

std::string_view trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t end = line.find(',', start);
    parts.push_back(trim(line.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start)));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

/// Refuses the table: "<source>: line <n>: <rule>".
[[noreturn]] void fail(const std::string& source, std::size_t line, std::string_view rule) {
  throw InputTableError(concat({source, ": line ", std::to_string(line), ": ", rule}));
}

/// What a header column holds: the time or one of the torques.
struct Column {
  bool time = false;
  InputColumn input = kTDelta;  ///< for a torque
};

/// The column a header field names: "NAME" or "NAME [UNIT]", UNIT the column's own.
Column header_column(std::string_view field, std::size_t column_number, const std::string& source, std::size_t line) {
  if (field.empty()) fail(source, line, concat({"column ", std::to_string(column_number), " has no name"}));
  std::string_view name = field;
  std::optional<std::string_view> unit;
  if (const std::size_t open = field.find('['); open != std::string_view::npos) {
    if (field.back() != ']' || field.find(']') != field.size() - 1)
      fail(source, line, concat({"column '", field, "' is not NAME or NAME [UNIT]"}));
    name = trim(field.substr(0, open));
    unit = trim(field.substr(open + 1, field.size() - open - 2));
  }
  Column column;
  if (name == kTimeName) {
    column.time = true;
  } else {
    bool known = false;
    for (int i = 0; i < kInputColumnCount; ++i) {
      if (name == kInputColumnNames[i]) {
        column.input = static_cast<InputColumn>(i);
        known = true;
      }
    }
    if (!known)
      fail(source, line, concat({"unknown column '", field, "' (the columns are t, T_phi, T_delta, T_thetaR)"}));
  }
  const std::string_view expected = column.time ? kTimeUnit : kTorqueUnit;
  if (unit && *unit != expected)
    fail(source, line, concat({"column '", field, "': the unit of ", name, " must be [", expected, "] or none"}));
  return column;
}

/// The header's columns, in order: t first, T_delta among them, none twice.
std::vector<Column> header_columns(std::string_view line_text, const std::string& source, std::size_t line) {
  std::vector<Column> columns;
  std::vector<bool> seen(kInputColumnCount, false);
  const std::vector<std::string_view> names = fields(line_text);
  for (std::size_t c = 0; c < names.size(); ++c) {
    const Column column = header_column(names[c], c + 1, source, line);
    if (c == 0 && !column.time) fail(source, line, concat({"the first column must be t, not '", names[c], "'"}));
    if (c > 0 && column.time) fail(source, line, "the column t appears twice");
    if (!column.time) {
      if (seen[column.input])
        fail(source, line, concat({"the column ", kInputColumnNames[column.input], " appears twice"}));
      seen[column.input] = true;
    }
    columns.push_back(column);
  }
  if (!seen[kTDelta])
    fail(source, line, "no T_delta column (a table has t and T_delta, and T_phi and T_thetaR if wanted)");
  return columns;
}

double finite_field(std::string_view field, std::string_view name, const std::string& source, std::size_t line) {
  const std::optional<double> value = parse_number(field);
  if (!value || !std::isfinite(*value)) fail(source, line, concat({name, " = '", field, "' is not a finite number"}));
  return *value;
}

/// Appends one row to the table, its time after the previous row's (or, the first, at 0 or before).
void add_row(std::string_view line_text, const std::vector<Column>& columns, InputTable& table,
             const std::string& source, std::size_t line) {
  const std::vector<std::string_view> values = fields(line_text);
  if (values.size() != columns.size())
    fail(source, line,
         concat({std::to_string(values.size()), " fields, but the header has ", std::to_string(columns.size())}));
  const double t = finite_field(values[0], kTimeName, source, line);
  if (table.t.empty() && t > 0.0)
    fail(source, line,
         concat(
             {"the first row's t = ", format_short(t), " must be 0 or less (the table covers the start of the run)"}));
  if (!table.t.empty() && !(t > table.t.back()))
    fail(source, line,
         concat(
             {"t = ", format_short(t), " is not greater than the previous row's t = ", format_short(table.t.back())}));
  table.t.push_back(t);
  for (std::size_t c = 1; c < columns.size(); ++c) {
    const InputColumn input = columns[c].input;
    table.values[input].push_back(finite_field(values[c], kInputColumnNames[input], source, line));
  }
}

}  // namespace

InputTable parse_input_table(std::string_view text, const std::string& source) {
  InputTable table;
  std::vector<Column> columns;
  std::size_t header_line = 0;
  std::size_t line = 0;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line_text = text.substr(start, end - start);
    start = end + 1;
    ++line;
    if (!line_text.empty() && line_text.back() == '\r') line_text.remove_suffix(1);
    if (trim(line_text).empty()) continue;
    if (columns.empty()) {
      columns = header_columns(line_text, source, line);
      header_line = line;
    } else {
      add_row(line_text, columns, table, source, line);
    }
  }
  if (columns.empty())
    throw InputTableError(
        concat({source, ": the file is empty (a table has a header row naming t and T_delta, then rows)"}));
  if (table.t.empty()) fail(source, header_line, "the header is followed by no row");
  return table;
}

InputTable read_input_table(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::string text;
  try {  // the parameter files' opening: the reason a file cannot be opened, a folder named as such
    std::ifstream in = open_for_reading(path);
    char chunk[1 << 16];
    while (text.size() <= kMaxInputTableBytes && in.read(chunk, sizeof chunk).gcount() > 0)
      text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (in.bad()) throw InputTableError(concat({source, ": cannot be read (read error)"}));
  } catch (const ParameterError& error) {
    throw InputTableError(error.what());
  }
  if (text.size() > kMaxInputTableBytes)
    throw InputTableError(concat({source, ": larger than 256 MiB, far more than an input table needs"}));
  return parse_input_table(text, source);
}

}  // namespace whipple
