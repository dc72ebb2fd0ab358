#include "row_codec.hpp"

#include <cstdint>
#include <cstring>
#include <iterator>
#include <type_traits>

#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"

namespace whipple::study {
namespace {

enum RowKind : std::uint8_t { kRunRow = 1, kBoundaryRow = 2 };

[[noreturn]] void malformed_row(std::string_view why) {
  throw ComputationError(concat({"a study row received from another rank is malformed: ", why}));
}

/// Appends values as their bytes.
class RowWriter {
 public:
  explicit RowWriter(std::string& bytes) : bytes_(bytes) {}
  template <class T>
  void raw(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void text(const std::string& value) {
    raw(static_cast<std::uint64_t>(value.size()));
    bytes_.append(value);
  }
  template <class T>
  void optional(const std::optional<T>& value) {
    raw(static_cast<std::uint8_t>(value.has_value()));
    if (value) raw(*value);
  }

 private:
  std::string& bytes_;
};

/// Reads what RowWriter wrote, refusing to read past the end or an enumerator out of range.
class RowReader {
 public:
  explicit RowReader(std::string_view bytes) : bytes_(bytes) {}
  bool done() const { return bytes_.empty(); }
  template <class T>
  T raw() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof value).data(), sizeof value);
    return value;
  }
  std::string text() { return std::string(take(raw<std::uint64_t>())); }
  template <class T>
  std::optional<T> optional() {
    if (raw<std::uint8_t>() == 0) return std::nullopt;
    return raw<T>();
  }
  Outcome outcome() { return enumerator<Outcome>(kOutcomeCount); }
  StartQuantity quantity() { return enumerator<StartQuantity>(std::size(kStartQuantities)); }

 private:
  std::string_view take(std::uint64_t size) {
    if (size > bytes_.size()) malformed_row("it ends in the middle of a row");
    const std::string_view part = bytes_.substr(0, size);
    bytes_.remove_prefix(size);
    return part;
  }
  template <class E>
  E enumerator(std::size_t count) {
    const E value = raw<E>();
    if (static_cast<std::size_t>(value) >= count) malformed_row("an enumerator out of range");
    return value;
  }
  std::string_view bytes_;
};

void write_row(RowWriter& out, const RunRecord& r) {
  out.raw(kRunRow);
  out.raw(r.run);
  out.text(r.hash);
  out.text(r.bicycle);
  out.raw(r.start);
  out.raw(r.outcome);
  out.text(r.message);
  for (double x : {r.end_time, r.final_speed, r.final_lean, r.final_steer, r.max_abs_lean, r.energy_drift,
                   r.holonomic_residual, r.nonholonomic_residual, r.cpu_seconds})
    out.raw(x);
  out.optional(r.decided_time);
  out.optional(r.fall_time);
  out.raw(r.steps);
}

RunRecord read_run_row(RowReader& in) {
  RunRecord r;
  r.run = in.raw<long>();
  r.hash = in.text();
  r.bicycle = in.text();
  r.start = in.raw<InitialConditions>();
  r.outcome = in.outcome();
  r.message = in.text();
  for (double* x : {&r.end_time, &r.final_speed, &r.final_lean, &r.final_steer, &r.max_abs_lean, &r.energy_drift,
                    &r.holonomic_residual, &r.nonholonomic_residual, &r.cpu_seconds})
    *x = in.raw<double>();
  r.decided_time = in.optional<double>();
  r.fall_time = in.optional<double>();
  r.steps = in.raw<long>();
  return r;
}

void write_row(RowWriter& out, const BoundaryRecord& b) {
  out.raw(kBoundaryRow);
  out.raw(b.task);
  out.text(b.hash);
  out.text(b.bicycle);
  out.raw(b.speed);
  out.raw(b.push);
  out.optional(b.recovers);
  out.optional(b.does_not_recover);
  out.optional(b.outcome_above);
  out.raw(static_cast<std::uint64_t>(b.edges.size()));
  for (const BoundaryEdge& edge : b.edges) {
    out.raw(edge.low);
    out.raw(edge.high);
    out.raw(edge.at_low);
    out.raw(edge.at_high);
  }
  out.raw(static_cast<std::uint8_t>(b.converged));
  out.optional(b.linear_push);
  out.raw(b.runs);
  out.raw(b.cpu_seconds);
}

BoundaryRecord read_boundary_row(RowReader& in) {
  BoundaryRecord b;
  b.task = in.raw<long>();
  b.hash = in.text();
  b.bicycle = in.text();
  b.speed = in.raw<double>();
  b.push = in.quantity();
  b.recovers = in.optional<double>();
  b.does_not_recover = in.optional<double>();
  if (in.raw<std::uint8_t>() != 0) b.outcome_above = in.outcome();
  for (auto edges = in.raw<std::uint64_t>(); edges > 0; --edges) {
    BoundaryEdge& edge = b.edges.emplace_back();
    edge.low = in.raw<double>();
    edge.high = in.raw<double>();
    edge.at_low = in.outcome();
    edge.at_high = in.outcome();
  }
  b.converged = in.raw<std::uint8_t>() != 0;
  b.linear_push = in.optional<double>();
  b.runs = in.raw<long>();
  b.cpu_seconds = in.raw<double>();
  return b;
}

}  // namespace

void append_row(const Row& row, std::string& bytes) {
  RowWriter out(bytes);
  std::visit([&out](const auto& record) { write_row(out, record); }, row);
}

void decode_rows(std::string_view bytes, std::vector<Row>& rows) {
  RowReader in(bytes);
  while (!in.done()) {
    const auto kind = in.raw<std::uint8_t>();
    if (kind == kRunRow)
      rows.emplace_back(read_run_row(in));
    else if (kind == kBoundaryRow)
      rows.emplace_back(read_boundary_row(in));
    else
      malformed_row("a row of an unknown kind");
  }
}

}  // namespace whipple::study
