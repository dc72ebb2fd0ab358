#include "row_codec.hpp"

#include <nlohmann/json.hpp>

#include "edges_json.hpp"

#include <cmath>
#include <limits>

namespace whipple::study {
namespace {

// Named apart from the descriptions' ordered Json (description_text.hpp), beside it in a unity batch.
using RowJson = nlohmann::json;

// JSON has no infinities or NaN: those travel as text.
RowJson number(double x) {
  if (std::isfinite(x)) return x;
  return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
}
double number(const RowJson& j) {
  if (!j.is_string()) return j.get<double>();
  const std::string text = j.get<std::string>();
  if (text == "nan") return std::numeric_limits<double>::quiet_NaN();
  return text == "inf" ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
}

RowJson optional_number(const std::optional<double>& x) { return x ? RowJson::array({number(*x)}) : RowJson::array(); }
std::optional<double> optional_number(const RowJson& j) {
  if (j.empty()) return std::nullopt;
  return number(j.at(0));
}

RowJson encode(const RunRecord& r) {
  const InitialConditions& s = r.start;
  return {
      {"run", r.run},
      {"hash", r.hash},
      {"bicycle", r.bicycle},
      {"start", {number(s.v), number(s.phi), number(s.delta), number(s.phi_dot), number(s.delta_dot), number(s.psi)}},
      {"outcome", static_cast<int>(r.outcome)},
      {"message", r.message},
      {"numbers",
       {number(r.end_time), number(r.final_speed), number(r.final_lean), number(r.final_steer), number(r.max_abs_lean),
        number(r.energy_drift), number(r.holonomic_residual), number(r.nonholonomic_residual), number(r.cpu_seconds)}},
      {"decided_time", optional_number(r.decided_time)},
      {"fall_time", optional_number(r.fall_time)},
      {"steps", r.steps}};
}

RunRecord decode_run(const RowJson& j) {
  RunRecord r;
  r.run = j.at("run").get<long>();
  r.hash = j.at("hash").get<std::string>();
  r.bicycle = j.at("bicycle").get<std::string>();
  const RowJson& s = j.at("start");
  r.start.v = number(s.at(0));
  r.start.phi = number(s.at(1));
  r.start.delta = number(s.at(2));
  r.start.phi_dot = number(s.at(3));
  r.start.delta_dot = number(s.at(4));
  r.start.psi = number(s.at(5));
  r.outcome = static_cast<Outcome>(j.at("outcome").get<int>());
  r.message = j.at("message").get<std::string>();
  const RowJson& n = j.at("numbers");
  double* fields[] = {&r.end_time,           &r.final_speed,           &r.final_lean,
                      &r.final_steer,        &r.max_abs_lean,          &r.energy_drift,
                      &r.holonomic_residual, &r.nonholonomic_residual, &r.cpu_seconds};
  for (std::size_t i = 0; i < std::size(fields); ++i) *fields[i] = number(n.at(i));
  r.decided_time = optional_number(j.at("decided_time"));
  r.fall_time = optional_number(j.at("fall_time"));
  r.steps = j.at("steps").get<long>();
  return r;
}

RowJson encode(const BoundaryRecord& b) {
  return {{"task", b.task},
          {"hash", b.hash},
          {"bicycle", b.bicycle},
          {"speed", number(b.speed)},
          {"push", static_cast<int>(b.push)},
          {"recovers", optional_number(b.recovers)},
          {"does_not_recover", optional_number(b.does_not_recover)},
          {"outcome_above", b.outcome_above ? RowJson::array({static_cast<int>(*b.outcome_above)}) : RowJson::array()},
          {"edges", edges_json(b.edges)},
          {"converged", b.converged},
          {"linear_push", optional_number(b.linear_push)},
          {"runs", b.runs},
          {"cpu_seconds", number(b.cpu_seconds)}};
}

BoundaryRecord decode_boundary(const RowJson& j) {
  BoundaryRecord b;
  b.task = j.at("task").get<long>();
  b.hash = j.at("hash").get<std::string>();
  b.bicycle = j.at("bicycle").get<std::string>();
  b.speed = number(j.at("speed"));
  b.push = static_cast<StartQuantity>(j.at("push").get<int>());
  b.recovers = optional_number(j.at("recovers"));
  b.does_not_recover = optional_number(j.at("does_not_recover"));
  if (const RowJson& above = j.at("outcome_above"); !above.empty())
    b.outcome_above = static_cast<Outcome>(above.at(0).get<int>());
  try {
    b.edges = edges_from_json(j.at("edges").get<std::string>());
  } catch (const std::invalid_argument& error) {
    throw ComputationError(std::string("a study row received from another rank is malformed: ") + error.what());
  }
  b.converged = j.at("converged").get<bool>();
  b.linear_push = optional_number(j.at("linear_push"));
  b.runs = j.at("runs").get<long>();
  b.cpu_seconds = number(j.at("cpu_seconds"));
  return b;
}

}  // namespace

std::string encode_row(const Row& row) {
  if (const auto* run = std::get_if<RunRecord>(&row)) return RowJson{{"run", encode(*run)}}.dump();
  return RowJson{{"boundary", encode(std::get<BoundaryRecord>(row))}}.dump();
}

Row decode_row(const std::string& text) {
  try {
    const RowJson j = RowJson::parse(text);
    if (j.contains("run")) return decode_run(j.at("run"));
    return decode_boundary(j.at("boundary"));
  } catch (const RowJson::exception& error) {
    throw ComputationError(std::string("a study row received from another rank is malformed: ") + error.what());
  }
}

}  // namespace whipple::study
