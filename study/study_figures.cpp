#include "whipple/study/study_figures.hpp"

#include <limits>
#include <optional>

#include "map_cells.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/csv.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/study/study_runs.hpp"

namespace whipple::study {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The most points a map's CSV holds: beyond it, a grid's map is drawn from cells of
// neighbouring grid points (map_cells.hpp, kMapSide groups a side) and a random sample's from
// its first kMapPoints runs. A cell is then a few pixels of the figure; the bound keeps small
// the Python that draws it, which reads the whole CSV, and the SVG, a path a cell
// (docs/studies.md, "Figures").
constexpr std::size_t kMapSide = 200;
constexpr std::size_t kMapPoints = kMapSide * kMapSide;

std::string header_of(StartQuantity quantity) { return concat({to_string(quantity), " [", unit_of(quantity), "]"}); }

/// The quantities a map is drawn over: the first two the grid or the sample varies.
std::vector<StartQuantity> varied_quantities(const StudyDescription& description) {
  std::vector<StartQuantity> varied;
  if (description.random) {
    for (const SampleRange& range : description.random->ranges) varied.push_back(range.quantity);
  } else {
    for (const GridAxis& axis : description.grid) varied.push_back(axis.quantity);
  }
  return varied;
}

/// On a grid, a run is on the map when every axis after the first two is at its first value.
/// `text` as an SQL string literal: quoted, its quotes doubled.
std::string sql_text(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    quoted += c;
    if (c == '\'') quoted += c;
  }
  quoted += '\'';
  return quoted;
}

bool on_map(const StudyDescription& description, const RunRecord& run) {
  for (std::size_t a = 2; !description.random && a < description.grid.size(); ++a)
    if (value_of(run.start, description.grid[a].quantity) != description.grid[a].values.front()) return false;
  return true;
}

std::string csv_line(const MapPoint& point) {
  std::string line;
  for (double x : point) {
    if (!line.empty()) line += ',';
    line += csv_number(x);
  }
  line += '\n';
  return line;
}

MapPoint map_point(const StudyDescription& description, const RunRecord& run) {
  const std::vector<StartQuantity> varied = varied_quantities(description);
  const std::optional<double> time = run.decided_time ? run.decided_time : run.fall_time;
  return {value_of(run.start, varied[0]), value_of(run.start, varied[1]), static_cast<double>(run.outcome),
          time.value_or(kNaN), run.final_speed};
}

/// The map's points of the runs `where` selects (one bicycle's), streamed from the database's
/// cursor into `csv`: every run on the map, or at most kMapPoints of them (kMapPoints above).
void write_map(AtomicFileWriter& csv, const StudyDescription& description, const StudyDatabase& database,
               const std::string& where) {
  const long points = description.starts_per_bicycle();
  if (description.random ||
      static_cast<double>(description.grid[0].values.size()) * static_cast<double>(description.grid[1].values.size()) <=
          static_cast<double>(kMapPoints)) {
    std::size_t written = 0;
    database.for_each_run(
        [&](const RunRecord& run) {
          if (!on_map(description, run) || written == kMapPoints) return;
          csv.write(csv_line(map_point(description, run)));
          ++written;
        },
        where);
    return;
  }
  const std::vector<double>& x = description.grid[0].values;
  const std::vector<double>& y = description.grid[1].values;
  long y_stride = 1;  // of the grid index, the last axis fastest (study_runs.hpp)
  for (std::size_t a = 2; a < description.grid.size(); ++a)
    y_stride *= static_cast<long>(description.grid[a].values.size());
  const long x_stride = y_stride * static_cast<long>(y.size());
  MapCells cells(x, y, kMapSide);
  database.for_each_run(
      [&](const RunRecord& run) {
        if (!on_map(description, run)) return;
        const long point = run.run % points;
        cells.add(static_cast<std::size_t>(point / x_stride % static_cast<long>(x.size())),
                  static_cast<std::size_t>(point / y_stride % static_cast<long>(y.size())), run);
      },
      where);
  for (const MapPoint& point : cells.points()) csv.write(csv_line(point));
}

CsvTable critical_speeds_table(const BicycleSpeeds& speeds) {
  return {{"v_d [m/s]", "v_w [m/s]", "v_c [m/s]"},
          {{speeds.v_d.value_or(kNaN), speeds.v_w.value_or(kNaN), speeds.v_c.value_or(kNaN)}}};
}

}  // namespace

bool has_study_figures(const StudyDescription& description) {
  return varied_quantities(description).size() >= 2 || description.boundary.has_value();
}

std::vector<std::string> draw_study_figures(const std::filesystem::path& dir, const StudyDescription& description,
                                            const StudyDatabase& database, const std::filesystem::path& python) {
  const std::vector<StartQuantity> varied = varied_quantities(description);
  const std::vector<BoundaryRecord> boundaries = database.boundaries();
  std::vector<FigureSpec> figures;
  for (std::size_t b = 0; b < description.bicycles.size(); ++b) {
    const std::string& name = description.bicycles[b].name;
    const std::string suffix = description.bicycles.size() > 1 ? concat({"-", std::to_string(b)}) : "";
    const std::string speeds_csv = concat({"critical_speeds", suffix, ".csv"});
    write_csv(dir / speeds_csv, critical_speeds_table(database.identity().bicycles[b]));
    if (varied.size() >= 2) {
      // Streamed from the database's cursor, the bicycle's runs alone: constant memory.
      const std::string outcomes_csv = concat({"outcomes", suffix, ".csv"});
      AtomicFileWriter outcomes(dir / outcomes_csv);
      outcomes.write(
          concat({header_of(varied[0]), ",", header_of(varied[1]), ",outcome,time [s],final_speed [m/s]\n"}));
      write_map(outcomes, description, database, concat({"bicycle = ", sql_text(name)}));
      outcomes.commit();
      figures.push_back({"outcome_map",
                         concat({"outcome_map", suffix}),
                         concat({"Outcomes: ", name}),
                         {outcomes_csv, speeds_csv},
                         ""});
      figures.push_back({"time_map",
                         concat({"time_map", suffix}),
                         concat({"Time to the outcome: ", name}),
                         {outcomes_csv, speeds_csv},
                         ""});
    }
    if (description.boundary) {
      const BoundarySearch& search = *description.boundary;
      const std::string unit = concat({" [", unit_of(search.push), "]"});
      CsvTable curve{{"speed [m/s]", "recovers" + unit, "does_not_recover" + unit, "linear_push" + unit, "converged"},
                     {}};
      // Every interval of recovering pushes, from the edges: one row per interval.
      CsvTable intervals{{"speed [m/s]", "from" + unit, "to" + unit}, {}};
      for (const BoundaryRecord& row : boundaries) {
        if (row.bicycle != name) continue;
        curve.rows.push_back({row.speed, row.recovers.value_or(kNaN), row.does_not_recover.value_or(kNaN),
                              row.linear_push.value_or(kNaN), row.converged ? 1.0 : 0.0});
        double from = 0.0;
        bool recovering =
            !row.edges.empty() ? row.edges.front().at_low == Outcome::recovered : row.recovers.has_value();
        for (const BoundaryEdge& edge : row.edges) {
          if (recovering) intervals.rows.push_back({row.speed, from, edge.low});
          from = edge.high;
          recovering = edge.at_high == Outcome::recovered;
        }
        if (recovering) intervals.rows.push_back({row.speed, from, search.max});
      }
      const std::string boundary_csv = concat({"boundary", suffix, ".csv"});
      const std::string intervals_csv = concat({"recovering", suffix, ".csv"});
      write_csv(dir / boundary_csv, curve);
      write_csv(dir / intervals_csv, intervals);
      figures.push_back({"boundary",
                         concat({"boundary", suffix}),
                         concat({"Recoverable push: ", name}),
                         {boundary_csv, speeds_csv, intervals_csv},
                         header_of(search.push)});
    }
  }
  if (figures.empty()) return {};
  return draw_figures(dir, figures, python);
}

}  // namespace whipple::study
