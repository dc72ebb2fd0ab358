// The cells a large grid's outcome map is drawn from: neighbouring grid values grouped, each
// cell's most frequent outcome and mean times, every run counted once.
#include <gtest/gtest.h>

#include <cmath>

#include "study/map_cells.hpp"

namespace {

using namespace whipple::study;

RunRecord run_of(Outcome outcome, std::optional<double> time, double final_speed) {
  RunRecord run;
  run.outcome = outcome;
  (outcome == Outcome::fell ? run.fall_time : run.decided_time) = time;
  run.final_speed = final_speed;
  return run;
}

TEST(StudyMapCells, NeighboursGroupedIntoCellsOfTheirMostFrequentOutcome) {
  // x: 5 values in 2 groups (0, 1, 2 | 3, 4); y: 2 values in 2 groups of one.
  const std::vector<double> x = {0, 1, 2, 3, 4}, y = {10, 20};
  MapCells cells(x, y, 2);
  for (std::size_t ix = 0; ix < x.size(); ++ix) {
    const Outcome outcome = ix == 1 ? Outcome::fell : Outcome::recovered;
    cells.add(ix, 0, run_of(outcome, 1.0 + static_cast<double>(ix), 4.0));
    cells.add(ix, 1, run_of(Outcome::undecided, std::nullopt, 2.0 * static_cast<double>(ix)));
  }
  const std::vector<MapPoint> points = cells.points();
  ASSERT_EQ(points.size(), 4u);
  // Sums of a few small whole numbers and halves: exact in binary, so compared exactly.
  EXPECT_EQ(points[0], (MapPoint{1.0, 10.0, static_cast<double>(Outcome::recovered), 2.0, 4.0}));
  EXPECT_EQ(points[1], (MapPoint{3.5, 10.0, static_cast<double>(Outcome::recovered), 4.5, 4.0}));
  EXPECT_EQ(points[2][0], 1.0);
  EXPECT_EQ(points[2][1], 20.0);
  EXPECT_EQ(points[2][2], static_cast<double>(Outcome::undecided));
  EXPECT_TRUE(std::isnan(points[2][3])) << "no run of the cell has a time";
  EXPECT_EQ(points[2][4], 2.0);
  EXPECT_EQ(points[3][4], 7.0);
}

TEST(StudyMapCells, AGridNoLargerThanTheCellsKeepsEveryPointAndLeavesEmptyCellsOut) {
  const std::vector<double> x = {0.5, 1.5}, y = {-1, 0, 1};
  MapCells cells(x, y, 500);
  cells.add(1, 2, run_of(Outcome::capsizes, 0.25, 5.0));
  const std::vector<MapPoint> points = cells.points();
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0], (MapPoint{1.5, 1.0, static_cast<double>(Outcome::capsizes), 0.25, 5.0}));
}

}  // namespace
