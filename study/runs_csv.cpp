#include "whipple/study/runs_csv.hpp"

#include "whipple/common/csv.hpp"
#include "whipple/study/run_columns.hpp"

namespace whipple::study {
namespace {

std::string cell_text(const RunCell& cell) {
  if (const long* integer = std::get_if<long>(&cell)) return std::to_string(*integer);
  if (const auto* number = std::get_if<std::optional<double>>(&cell)) return csv_number(*number);
  return csv_text(std::get<std::string>(cell));
}

}  // namespace

std::string runs_csv(const std::vector<RunRecord>& runs) {
  const std::vector<RunColumn>& columns = run_columns();
  std::string csv;
  std::vector<std::string> cells;
  for (const RunColumn& column : columns) cells.push_back(column.header());
  csv += csv_row(cells);
  for (const RunRecord& r : runs) {
    cells.clear();
    for (const RunColumn& column : columns) cells.push_back(cell_text(column.value(r)));
    csv += csv_row(cells);
  }
  return csv;
}

}  // namespace whipple::study
