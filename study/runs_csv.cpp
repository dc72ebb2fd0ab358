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

std::string runs_csv_header() {
  std::vector<std::string> cells;
  for (const RunColumn& column : run_columns()) cells.push_back(column.header());
  return csv_row(cells);
}

std::string runs_csv_row(const RunRecord& run) {
  std::vector<std::string> cells;
  for (const RunColumn& column : run_columns()) cells.push_back(cell_text(column.value(run)));
  return csv_row(cells);
}

std::string runs_csv(const std::vector<RunRecord>& runs) {
  std::string csv = runs_csv_header();
  for (const RunRecord& run : runs) csv += runs_csv_row(run);
  return csv;
}

}  // namespace whipple::study
