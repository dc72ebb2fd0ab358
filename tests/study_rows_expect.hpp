// Shared by the study tests: two databases hold the same rows, bit for bit, in every field
// but the processor time.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "whipple/study/study_database.hpp"

namespace whipple::study {

/// Every reproducible field of the runs (all but the processor time) equal, bit for bit.
inline void expect_same_rows(const StudyDatabase& a, const StudyDatabase& b) {
  const std::vector<RunRecord> x = a.runs(), y = b.runs();
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    RunRecord r = x[i], s = y[i];
    r.cpu_seconds = s.cpu_seconds = 0;
    EXPECT_EQ(r.run, s.run);
    EXPECT_EQ(r.hash, s.hash) << "run " << r.run;
    EXPECT_EQ(r.outcome, s.outcome) << "run " << r.run;
    EXPECT_EQ(r.message, s.message) << "run " << r.run;
    for (auto field : {&RunRecord::end_time, &RunRecord::final_speed, &RunRecord::final_lean, &RunRecord::final_steer,
                       &RunRecord::max_abs_lean, &RunRecord::energy_drift, &RunRecord::holonomic_residual,
                       &RunRecord::nonholonomic_residual})
      EXPECT_EQ(std::memcmp(&(r.*field), &(s.*field), sizeof(double)), 0) << "run " << r.run;
    EXPECT_EQ(r.decided_time, s.decided_time) << "run " << r.run;
    EXPECT_EQ(r.fall_time, s.fall_time) << "run " << r.run;
    EXPECT_EQ(r.steps, s.steps) << "run " << r.run;
  }
  const std::vector<BoundaryRecord> p = a.boundaries(), q = b.boundaries();
  ASSERT_EQ(p.size(), q.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p[i].hash, q[i].hash);
    EXPECT_EQ(p[i].recovers, q[i].recovers);
    EXPECT_EQ(p[i].does_not_recover, q[i].does_not_recover);
    EXPECT_EQ(p[i].converged, q[i].converged);
    EXPECT_EQ(p[i].linear_push, q[i].linear_push);
    ASSERT_EQ(p[i].edges.size(), q[i].edges.size());
    for (std::size_t e = 0; e < p[i].edges.size(); ++e) {
      EXPECT_EQ(p[i].edges[e].low, q[i].edges[e].low);
      EXPECT_EQ(p[i].edges[e].high, q[i].edges[e].high);
    }
    EXPECT_EQ(p[i].runs, q[i].runs);
  }
}

}  // namespace whipple::study
