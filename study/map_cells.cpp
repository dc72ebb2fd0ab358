#include "map_cells.hpp"

#include <algorithm>
#include <limits>

namespace whipple::study {
namespace {

/// The group of index `i` of `count` values cut into `groups` groups of neighbours.
std::size_t group_of(std::size_t i, std::size_t count, std::size_t groups) { return i * groups / count; }

}  // namespace

std::vector<double> MapCells::middles(const std::vector<double>& values, std::size_t groups) {
  std::vector<double> middle(groups);
  for (std::size_t g = 0; g < groups; ++g) {
    // The first and last index of group g: those i with i * groups / count == g.
    const std::size_t first = (g * values.size() + groups - 1) / groups;
    const std::size_t last = ((g + 1) * values.size() + groups - 1) / groups - 1;
    middle[g] = 0.5 * (values[first] + values[last]);
  }
  return middle;
}

MapCells::MapCells(const std::vector<double>& x, const std::vector<double>& y, std::size_t side)
    : x_middle_(middles(x, std::min(side, x.size()))),
      y_middle_(middles(y, std::min(side, y.size()))),
      x_values_(x.size()),
      y_values_(y.size()),
      cells_(x_middle_.size() * y_middle_.size()) {}

void MapCells::add(std::size_t ix, std::size_t iy, const RunRecord& run) {
  Cell& cell =
      cells_[group_of(iy, y_values_, y_middle_.size()) * x_middle_.size() + group_of(ix, x_values_, x_middle_.size())];
  ++cell.outcomes[static_cast<std::size_t>(run.outcome)];
  cell.speed_sum += run.final_speed;
  if (const std::optional<double> time = run.decided_time ? run.decided_time : run.fall_time) {
    cell.time_sum += *time;
    ++cell.timed;
  }
}

std::vector<MapPoint> MapCells::points() const {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<MapPoint> points;
  for (std::size_t gy = 0; gy < y_middle_.size(); ++gy) {
    for (std::size_t gx = 0; gx < x_middle_.size(); ++gx) {
      const Cell& cell = cells_[gy * x_middle_.size() + gx];
      long runs = 0;
      for (long n : cell.outcomes) runs += n;
      if (runs == 0) continue;
      const auto most = std::max_element(cell.outcomes.begin(), cell.outcomes.end()) - cell.outcomes.begin();
      points.push_back({x_middle_[gx], y_middle_[gy], static_cast<double>(most),
                        cell.timed > 0 ? cell.time_sum / static_cast<double>(cell.timed) : kNaN,
                        cell.speed_sum / static_cast<double>(runs)});
    }
  }
  return points;
}

}  // namespace whipple::study
