// The runs of a study and the boundary search, each a function of the description and its
// index alone: any worker, in any order, computes the same record bit for bit.
#pragma once

#include <string>

#include "whipple/simulation/simulation.hpp"
#include "whipple/simulation/simulation_options.hpp"
#include "whipple/study/study_description.hpp"
#include "whipple/study/study_records.hpp"

namespace whipple::study {

/// Where run `run` starts: which bicycle, from which initial conditions.
struct RunStart {
  std::size_t bicycle = 0;    ///< index into StudyDescription::bicycles
  InitialConditions initial;  ///< the study's start with the grid's or sample's values
};

/// The start of run `run` (0 <= run < run_count()): the bicycle slowest, then the grid's
/// axes in their order with the last fastest, or the run's own draw of the random sample.
RunStart run_start(const StudyDescription& description, long run);

/// The options of one simulation of the study.
SimulationOptions simulation_options(const StudyDescription& description, const RunStart& start);

/// 16 hex digits of `text`: its 64-bit FNV-1a hash (Fowler, Noll, Vo), a stable
/// fingerprint (not a cryptographic one).
std::string text_hash(const std::string& text);

/// text_hash of everything a run's result depends on: the bicycle's
/// parameters, the start, duration, output step, fall limit, integrator, tolerances, step
/// limit, the outcome rules and whipple's version, written with 17 significant digits.
/// `what` adds what else the result depends on (the boundary's search).
std::string run_hash(const StudyDescription& description, const RunStart& start, const std::string& what = {});

/// run_hash of boundary task `task` (search_boundary), the search's push, maximum and
/// tolerance included.
std::string boundary_hash(const StudyDescription& description, long task);

/// Simulates run `run` until its fate is decided or the maximum duration passes, and judges
/// it (outcome.hpp). A start the model cannot hold is recorded "refused" with the reason,
/// never thrown.
RunRecord simulate_run(const StudyDescription& description, long run);

/// A run of the study with the simulation it was judged on (`whipple study show`).
struct ShownRun {
  RunRecord record;             ///< simulate_run's record, bit for bit
  SimulationResult simulation;  ///< its samples; none for a refused start
};

/// simulate_run with the simulation kept.
ShownRun simulate_run_shown(const StudyDescription& description, long run);

/// The boundary at task `task` (0 <= task < boundary_count(): the bicycle slowest, then the
/// speeds): the start of the study at that speed, pushed by p in [0, max]. The pushes
/// 0, max / scan, ..., max are run, and between each two neighbours of which one recovers
/// and the other not, bisection narrows the change to an edge narrower than the tolerance:
/// every edge of the recovering set that the scan sees. Where a run was undecided the search
/// is repeated at twice the maximum duration, and the row is converged when both found the
/// same edges.
BoundaryRecord search_boundary(const StudyDescription& description, long task);

}  // namespace whipple::study
