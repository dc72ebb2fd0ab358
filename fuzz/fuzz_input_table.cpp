// libFuzzer target: the input tables' reader (whipple/simulation/input_table.hpp, what
// `whipple simulate --inputs FILE` reads) on any bytes. Each input must be refused with an
// InputTableError in one line or read into a table that keeps the documented rules; the
// table written back as CSV (every digit) must read as the same table, bit for bit, and its
// interpolation must give each row's own value at the row's time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "fuzz_checks.hpp"
#include "whipple/common/csv.hpp"
#include "whipple/simulation/input_table.hpp"

namespace {

using namespace whipple;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The table as CSV with whipple's headers, its columns in InputColumn order.
std::string written(const InputTable& table) {
  std::string text = "t [s]";
  for (int c = 0; c < kInputColumnCount; ++c)
    if (table.has(static_cast<InputColumn>(c))) text.append(",").append(kInputColumnNames[c]).append(" [N m]");
  text += '\n';
  for (std::size_t row = 0; row < table.t.size(); ++row) {
    text += csv_number(table.t[row]);
    for (int c = 0; c < kInputColumnCount; ++c)
      if (table.has(static_cast<InputColumn>(c))) text.append(",").append(csv_number(table.values[c][row]));
    text += '\n';
  }
  return text;
}

void require_rules(const InputTable& table) {
  if (table.t.empty() || !(table.t.front() <= 0.0)) fuzz::fail("a table without rows, or starting after 0");
  if (!table.has(kTDelta)) fuzz::fail("a table without T_delta");
  for (std::size_t row = 0; row < table.t.size(); ++row) {
    if (!std::isfinite(table.t[row]) || (row > 0 && !(table.t[row] > table.t[row - 1])))
      fuzz::fail("times not finite and strictly increasing");
    for (int c = 0; c < kInputColumnCount; ++c) {
      const auto& values = table.values[c];
      if (!values.empty() && (values.size() != table.t.size() || !std::isfinite(values[row])))
        fuzz::fail("a column without one finite value per time");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  InputTable table;
  try {
    table = parse_input_table(std::string(reinterpret_cast<const char*>(data), size), "input");
  } catch (const InputTableError& error) {
    fuzz::require_one_line(error.what());
    return 0;
  }
  require_rules(table);
  const InputTable again = parse_input_table(written(table), "written");
  if (again.t.size() != table.t.size()) fuzz::fail("the row count changed in the round trip");
  for (int c = 0; c < kInputColumnCount; ++c) {
    const auto column = static_cast<InputColumn>(c);
    if (again.has(column) != table.has(column)) fuzz::fail("a column changed in the round trip");
    if (!table.has(column)) continue;
    const InputFunction input = interpolated_input(table, column);
    for (std::size_t row = 0; row < table.t.size(); ++row) {
      if (!same_bits(again.t[row], table.t[row]) || !same_bits(again.values[c][row], table.values[c][row]))
        fuzz::fail("a value changed in the round trip");
      const double at_row = input(table.t[row], Vector8<double>::Zero(), Vector8<double>::Zero());
      if (!same_bits(at_row, table.values[c][row])) fuzz::fail("the interpolation at a row is not its value");
    }
  }
  return 0;
}
