// The outcome map of a grid too large to draw point by point, in constant memory: each of the
// map's two axes cut into at most `side` groups of neighbouring grid values (in the axis'
// order), and the runs of each cell of groups summed as they stream past.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// A point of the map as the figures read it: x, y, outcome (its value), time to the outcome
/// [s] (NaN: none), final speed [m/s].
using MapPoint = std::array<double, 5>;

class MapCells {
 public:
  /// The cells over grid axes of values `x` and `y`, at most `side` groups of each.
  MapCells(const std::vector<double>& x, const std::vector<double>& y, std::size_t side);

  /// Adds the run at grid indices `ix` of x and `iy` of y.
  void add(std::size_t ix, std::size_t iy, const RunRecord& run);

  /// One point per cell that holds runs, at the middle of its groups' first and last values:
  /// the outcome most of its runs had (the first in Outcome's order of those as frequent),
  /// the mean of their times to the outcome (of those that have one) and of their final speeds.
  std::vector<MapPoint> points() const;

 private:
  struct Cell {
    std::array<long, kOutcomeCount> outcomes{};
    double time_sum = 0, speed_sum = 0;
    long timed = 0;
  };
  /// The middle of each of `groups` groups of neighbouring `values`.
  static std::vector<double> middles(const std::vector<double>& values, std::size_t groups);

  std::vector<double> x_middle_, y_middle_;
  std::size_t x_values_, y_values_;
  std::vector<Cell> cells_;  // x group fastest
};

}  // namespace whipple::study
