// The canonical JSON of a study description (what the database keeps and the hashes cover)
// and the commented example `whipple study --example` prints.
#include "whipple/study/study_description.hpp"

#include <sstream>

#include "description_text.hpp"
#include "whipple/core/parameters_json.hpp"

namespace whipple::study {

using namespace detail;

namespace {

Json bicycle_json(const ParameterSet& bicycle) {
  std::ostringstream out;
  write_parameters_json(out, bicycle);
  return Json::parse(out.str());
}

Json start_json(const InitialConditions& start) {
  Json object = Json::object();
  for (StartQuantity quantity : kStartQuantities) object[to_string(quantity)] = value_of(start, quantity);
  return object;
}

Json grid_json(const std::vector<GridAxis>& grid) {
  Json object = Json::object();
  for (const GridAxis& axis : grid) object[to_string(axis.quantity)] = axis.values;
  return object;
}

Json random_json(const RandomSample& sample) {
  Json ranges = Json::object();
  for (const SampleRange& range : sample.ranges) ranges[to_string(range.quantity)] = {range.min, range.max};
  return {{"seed", sample.seed}, {"count", sample.count}, {"ranges", ranges}};
}

Json outcome_json(const FateRules& rules) {
  return {{"safety", rules.safety},
          {"weave_tolerance", rules.weave_tolerance},
          {"steady_rate", rules.steady_rate},
          {"steady_hold", rules.steady_hold}};
}

Json boundary_json(const std::optional<BoundarySearch>& search) {
  if (!search) return nullptr;
  return {{"push", to_string(search->push)},
          {"speeds", search->speeds},
          {"max", search->max},
          {"tolerance", search->tolerance},
          {"scan", search->scan}};
}

}  // namespace

std::string canonical_json(const StudyDescription& description) {
  Json document = Json::object();
  Json& bicycles = document["bicycles"] = Json::array();
  for (const ParameterSet& bicycle : description.bicycles) bicycles.push_back(bicycle_json(bicycle));
  if (description.accept_measured_inertia) document["accept_measured_inertia"] = true;
  document["start"] = start_json(description.start);
  if (description.random)
    document["random"] = random_json(*description.random);
  else if (!description.grid.empty())
    document["grid"] = grid_json(description.grid);
  document["max_duration"] = description.max_duration;
  document["output_step"] = description.output_step;
  document["fall_limit"] = description.fall_limit;
  document["integrator"] = to_string(description.integrator);
  document["rtol"] = description.rtol;
  document["atol"] = description.atol;
  document["max_steps"] = description.max_steps;
  document["outcome"] = outcome_json(description.rules);
  document["boundary"] = boundary_json(description.boundary);
  // One line, no spaces: nlohmann writes each double in the shortest form that reads back
  // exactly, so the text is a function of the description's values alone.
  return document.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::string example_description() {
  return R"(// A study description (docs/studies.md, "The description"). Comments are allowed;
// every field below shows its default, except "grid" and "boundary", which have none.
{
  // "benchmark", "simplified", a parameter file (.txt or .json, relative to this file's
  // folder), an inline {"name": ..., "parameters": {...}}, or a list of these.
  "bicycle": "benchmark",
  // true lets through a measured bicycle whose principal moments break the triangle
  // inequality (as --accept-measured-inertia does for the other commands), with a warning
  // for each such body.
  "accept_measured_inertia": false,
  // Copies of the one bicycle with one parameter set to each value, named "<name> c=<value>".
  // "vary": {"parameter": "c", "values": "0.04:0.12:0.02"},
  // The start of every run; the grid's or sample's values replace the quantities they vary.
  "start": {
    "speed": 4.6,      // forward speed [m/s]
    "lean": 0,         // [rad], |lean| below fall_limit
    "steer": 0,        // [rad]
    "lean_rate": 0,    // [rad/s]
    "steer_rate": 0,   // [rad/s]
    "yaw": 0           // [rad]
  },
  // Every combination of the axes, in this order, the last fastest. An axis is a number, a
  // list of numbers, or "START:STOP:STEP" (STOP included).
  "grid": {"speed": "1:10:0.5", "lean_rate": "0:3:0.25"},
  // Instead of "grid": count starts drawn uniformly from the ranges [min, max], seeded.
  // "random": {"seed": 1, "count": 1000, "ranges": {"speed": [0.5, 10], "lean": [-0.6, 0.6]}},
  "max_duration": 60,    // each run goes on until its outcome is decided, up to this [s]
  "output_step": 0.01,   // between the samples the outcome rules read [s]
  "fall_limit": 1.2,     // |lean| that ends a run "fell" [rad], in (0, pi/2)
  "integrator": "erk",   // "erk" (explicit Runge-Kutta, faster) or "ida" (BDF on the DAE)
  "rtol": 1e-8,          // relative tolerance, in [1e-14, 0.1]
  "atol": 1e-10,         // absolute tolerance [m, rad, m/s, rad/s], > 0
  "max_steps": 1000000,  // integrator steps after which a run ends "failed"
  // The constants of the outcome rules (docs/studies.md, "Outcomes"): near upright the
  // linear model decides once its slowest rate is `safety` times the neglected terms' rate;
  // a weave is bounded once its half amplitude and mean change by less than
  // `weave_tolerance` of it over a cycle; a turn is steady once both rates stay below
  // `steady_rate` for `steady_hold`, falling.
  "outcome": {
    "safety": 10,            // at least 1
    "weave_tolerance": 1e-2, // in (0, 0.1]
    "steady_rate": 1e-4,     // [rad/s]
    "steady_hold": 2         // [s], > 0
  },
  // At each speed, the pushes of "push" (replacing the start's value) that recover: 0,
  // max/scan, ..., max tried, then every change between recovered and not bisected down to
  // tolerance. Leave out for no search.
  "boundary": {
    "push": "lean_rate",  // lean, steer, lean_rate or steer_rate
    "speeds": "1:10:0.5", // [m/s]
    "max": 4,             // the largest push tried [unit of push]
    "tolerance": 1e-3,    // the bracket's width at the end [unit of push], in [1e-12 max, max)
    "scan": 40            // intervals of the scan of [0, max], 1 to 10,000
  }
}
)";
}

}  // namespace whipple::study
