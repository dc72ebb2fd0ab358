#include "whipple/study/study_description.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/json_path_watch.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/printable_text.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/validate_parameters.hpp"
#include "whipple/common/value_range.hpp"

namespace whipple::study {

namespace {

// Ordered, so that the grid's axes keep the order they are written in.
using Json = nlohmann::ordered_json;

constexpr long kMaxRuns = 100'000'000;
// Each bicycle gets its critical speeds computed and its own figures; the bound also keeps
// a long "vary" range from filling memory with copies.
constexpr std::size_t kMaxBicycles = 10'000;
constexpr std::size_t kMaxDescriptionBytes = 1 << 20;

constexpr std::array kQuantities{StartQuantity::speed,     StartQuantity::lean,
                                 StartQuantity::steer,     StartQuantity::lean_rate,
                                 StartQuantity::steer_rate, StartQuantity::yaw};
constexpr std::array kPushes{StartQuantity::lean, StartQuantity::steer, StartQuantity::lean_rate,
                             StartQuantity::steer_rate};

// ---------------------------------------------------------------------------------------
// Messages

/// "<source>: <field>: <rule>", or "<source>: <rule>" for the document as a whole.
[[noreturn]] void fail(const std::string& source, std::string_view field, std::string_view rule) {
  if (field.empty()) throw StudyDescriptionError(concat({source, ": ", rule}));
  throw StudyDescriptionError(concat({source, ": ", field, ": ", rule}));
}

std::string member_path(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : concat({parent, ".", key});
}

std::string element_path(std::string_view parent, std::size_t index) {
  return concat({parent, "[", std::to_string(index), "]"});
}

std::string joined(std::initializer_list<std::string_view> names) {
  std::string text;
  for (std::string_view name : names) text += text.empty() ? std::string(name) : concat({", ", name});
  return text;
}

template <std::size_t N>
std::string quantity_names(const std::array<StartQuantity, N>& quantities) {
  std::string text;
  for (StartQuantity quantity : quantities) text += concat({text.empty() ? "" : ", ", to_string(quantity)});
  return text;
}

std::string parameter_names() {
  std::string text;
  for (const ParameterField& field : kParameterFields) text += concat({text.empty() ? "" : ", ", field.name});
  return text;
}

// ---------------------------------------------------------------------------------------
// Parsing: the JSON tree, with what nlohmann does not report

Json parse_document(std::string_view text, const std::string& source) {
  JsonPathWatch<Json> watch;
  Json document;
  try {
    document = Json::parse(text, std::ref(watch), true, /*ignore_comments=*/true);
  } catch (const Json::out_of_range&) {  // a number beyond the range of a double (406)
    fail(source, watch.path(), "number outside the range of a double");
  } catch (const Json::exception& error) {
    fail(source, "", concat({"not valid JSON: ", error.what()}));
  }
  if (watch.repeated()) fail(source, *watch.repeated(), "repeated key");
  if (!document.is_object())
    fail(source, "", concat({"the description must be a JSON object, not ", document.type_name()}));
  return document;
}

// ---------------------------------------------------------------------------------------
// Parsing: typed values. Each reader knows the source and the path of its value.

struct Reader {
  const std::string& source;
  const std::filesystem::path& base_dir;

  [[noreturn]] void fail(std::string_view field, std::string_view rule) const {
    study::fail(source, field, rule);
  }

  [[noreturn]] void wrong_type(const Json& value, std::string_view field, std::string_view expected) const {
    fail(field, concat({"must be ", expected, ", not ", value.type_name()}));
  }

  void require_object(const Json& value, std::string_view field) const {
    if (!value.is_object()) wrong_type(value, field, "an object");
  }

  /// The keys of `object` must be among `known`.
  void check_keys(const Json& object, std::string_view field,
                  std::initializer_list<std::string_view> known) const {
    for (const auto& [key, value] : object.items())
      if (std::find(known.begin(), known.end(), key) == known.end())
        fail(member_path(field, key), concat({"unknown key; expected one of: ", joined(known)}));
  }

  /// `object[key]`, or nullptr when it is absent or null.
  static const Json* find(const Json& object, std::string_view key) {
    const auto entry = object.find(key);
    return entry == object.end() || entry->is_null() ? nullptr : &*entry;
  }

  double number(const Json& value, std::string_view field) const {
    if (!value.is_number()) wrong_type(value, field, "a number");
    return value.get<double>();
  }

  /// A whole number that `Integer` holds, written as an integer or as a number of integral
  /// value (1e6).
  template <typename Integer>
  Integer integer(const Json& value, std::string_view field) const {
    if (value.is_number_unsigned()) {
      const auto whole = value.get<std::uint64_t>();
      if (whole > static_cast<std::uint64_t>(std::numeric_limits<Integer>::max()))
        fail(field, concat({"must be at most ", std::to_string(std::numeric_limits<Integer>::max())}));
      return static_cast<Integer>(whole);
    }
    if (value.is_number_integer()) {
      const auto whole = value.get<std::int64_t>();
      if (whole < 0 && std::is_unsigned_v<Integer>) fail(field, "must not be negative");
      return static_cast<Integer>(whole);
    }
    const double real = number(value, field);
    // The limits of a 64-bit integer are powers of two, held exactly by a double.
    const double low = static_cast<double>(std::numeric_limits<Integer>::min());
    const double high = static_cast<double>(std::numeric_limits<Integer>::max());
    if (real != std::floor(real)) fail(field, concat({"must be a whole number, not ", format_short(real)}));
    if (real < low || real >= high)
      fail(field, concat({"must lie in [", format_short(low), ", ", format_short(high), ")"}));
    return static_cast<Integer>(real);
  }

  std::string text(const Json& value, std::string_view field) const {
    if (!value.is_string()) wrong_type(value, field, "a string");
    return value.get<std::string>();
  }

  StartQuantity quantity(std::string_view name, std::string_view field) const {
    const std::optional<StartQuantity> quantity = start_quantity_from_string(std::string(name));
    if (!quantity)
      fail(field, concat({"unknown key; expected one of: ", quantity_names(kQuantities)}));
    return *quantity;
  }

  /// A <values> field: a number, an array of numbers, or "START:STOP:STEP".
  std::vector<double> values(const Json& value, std::string_view field) const {
    if (value.is_number()) return {value.get<double>()};
    if (value.is_string()) {
      try {
        return parse_value_range(value.get<std::string>());
      } catch (const ValueRangeError& error) {
        fail(field, error.what());
      }
    }
    if (!value.is_array()) wrong_type(value, field, "a number, an array of numbers or \"START:STOP:STEP\"");
    std::vector<double> numbers;
    numbers.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) numbers.push_back(number(value[i], element_path(field, i)));
    return numbers;
  }

  /// `object[key]` read by `read` into `target`, if present.
  template <typename T, typename Read>
  void optional(const Json& object, std::string_view parent, std::string_view key, T& target,
                Read read) const {
    if (const Json* value = find(object, key)) target = read(*value, member_path(parent, key));
  }
  void optional_number(const Json& object, std::string_view parent, std::string_view key, double& target) const {
    optional(object, parent, key, target, [this](const Json& v, const std::string& f) { return number(v, f); });
  }

  const Json& required(const Json& object, std::string_view parent, std::string_view key) const {
    const Json* value = find(object, key);
    if (!value) fail(member_path(parent, key), "missing; it has no default");
    return *value;
  }
};

// ---------------------------------------------------------------------------------------
// Parsing: the sections

/// "benchmark", "simplified", or a parameter file (relative to the description's folder).
ParameterSet load_named_bicycle(const Reader& reader, const std::string& spec, const std::string& field) {
  if (spec == "benchmark" || spec == "simplified") return load_bicycle(spec);
  std::filesystem::path path(spec);
  if (path.extension() != ".json" && path.extension() != ".txt")
    reader.fail(field, concat({"'", spec,
                               "' is not 'benchmark', 'simplified' or the path of a .json or .txt "
                               "parameter file"}));
  if (path.is_relative()) path = reader.base_dir / path;
  return load_bicycle(path.string());
}

/// {"name": ..., "parameters": {...}} in the parameter JSON format.
ParameterSet inline_bicycle(const Reader& reader, const Json& entry, const std::string& field) {
  if (!entry.contains("name")) reader.fail(member_path(field, "name"), "missing; an inline bicycle needs a name");
  std::istringstream in(entry.dump());
  return read_parameters_json(in, concat({reader.source, ": ", field}), "");
}

ParameterSet bicycle_entry(const Reader& reader, const Json& entry, const std::string& field) {
  if (entry.is_string()) return load_named_bicycle(reader, entry.get<std::string>(), field);
  if (entry.is_object()) return inline_bicycle(reader, entry, field);
  reader.wrong_type(entry, field, "a bicycle name, a parameter file or an inline bicycle object");
}

/// "bicycle", or its canonical spelling "bicycles": one entry or a list of them.
std::vector<ParameterSet> read_bicycles(const Reader& reader, const Json& document) {
  const Json* singular = Reader::find(document, "bicycle");
  const Json* plural = Reader::find(document, "bicycles");
  if (singular && plural) reader.fail("bicycles", "give \"bicycle\" or \"bicycles\", not both");
  const std::string field = plural ? "bicycles" : "bicycle";
  const Json* value = plural ? plural : singular;
  if (!value) return {load_bicycle("benchmark")};
  if (!value->is_array()) return {bicycle_entry(reader, *value, field)};
  std::vector<ParameterSet> bicycles;
  for (std::size_t i = 0; i < value->size(); ++i)
    bicycles.push_back(bicycle_entry(reader, (*value)[i], element_path(field, i)));
  return bicycles;
}

/// A copy of `base` with `field` set to `value`, named "<name> <field>=<value>".
ParameterSet varied_copy(const Reader& reader, const ParameterSet& base, const ParameterField& field,
                         double value, const std::string& path) {
  ParameterSet copy = base;
  copy.values.*field.member = value;
  copy.name = concat({base.name, " ", field.name, "=", format_short(value)});
  try {
    whipple::validate(copy, concat({reader.source, ": ", path}));
  } catch (const ParameterError& error) {
    throw StudyDescriptionError(error.what());
  }
  return copy;
}

/// "vary": the one bicycle replaced by its copies with one parameter set to each value.
void apply_vary(const Reader& reader, const Json& document, std::vector<ParameterSet>& bicycles) {
  const Json* vary = Reader::find(document, "vary");
  if (!vary) return;
  reader.require_object(*vary, "vary");
  reader.check_keys(*vary, "vary", {"parameter", "values"});
  const std::string name = reader.text(reader.required(*vary, "vary", "parameter"), "vary.parameter");
  const ParameterField* field = find_field(name);
  if (!field)
    reader.fail("vary.parameter", concat({"'", name, "' is not a parameter; expected one of: ", parameter_names()}));
  const std::vector<double> values = reader.values(reader.required(*vary, "vary", "values"), "vary.values");
  if (values.empty()) reader.fail("vary.values", "has no values");
  if (values.size() > kMaxBicycles) reader.fail("vary.values", "gives more than 10,000 bicycles");
  if (bicycles.size() != 1)
    reader.fail("vary", concat({"varies one bicycle; the description has ", std::to_string(bicycles.size())}));
  std::vector<ParameterSet> copies;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::string path = element_path("vary.values", i);
    if (std::find(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(i), values[i]) !=
        values.begin() + static_cast<std::ptrdiff_t>(i))
      reader.fail(path, concat({"repeats the value ", format_short(values[i])}));
    copies.push_back(varied_copy(reader, bicycles.front(), *field, values[i], path));
  }
  bicycles = std::move(copies);
}

InitialConditions read_start(const Reader& reader, const Json& document) {
  InitialConditions start = StudyDescription{}.start;
  const Json* object = Reader::find(document, "start");
  if (!object) return start;
  reader.require_object(*object, "start");
  for (const auto& [key, value] : object->items()) {
    const std::string field = member_path("start", key);
    value_of(start, reader.quantity(key, field)) = reader.number(value, field);
  }
  return start;
}

std::vector<GridAxis> read_grid(const Reader& reader, const Json& document) {
  const Json* object = Reader::find(document, "grid");
  if (!object) return {};
  reader.require_object(*object, "grid");
  if (object->empty()) reader.fail("grid", "has no axes");
  std::vector<GridAxis> grid;
  for (const auto& [key, value] : object->items()) {
    const std::string field = member_path("grid", key);
    grid.push_back({reader.quantity(key, field), reader.values(value, field)});
  }
  return grid;
}

SampleRange read_range(const Reader& reader, const std::string& key, const Json& value,
                       const std::string& field) {
  const StartQuantity quantity = reader.quantity(key, field);
  if (!value.is_array() || value.size() != 2) reader.wrong_type(value, field, "an array [min, max]");
  return {quantity, reader.number(value[0], element_path(field, 0)), reader.number(value[1], element_path(field, 1))};
}

std::optional<RandomSample> read_random(const Reader& reader, const Json& document) {
  const Json* object = Reader::find(document, "random");
  if (!object) return std::nullopt;
  reader.require_object(*object, "random");
  reader.check_keys(*object, "random", {"seed", "count", "ranges"});
  RandomSample sample;
  reader.optional(*object, "random", "seed", sample.seed,
                  [&](const Json& v, const std::string& f) { return reader.integer<unsigned long>(v, f); });
  sample.count = reader.integer<long>(reader.required(*object, "random", "count"), "random.count");
  const Json& ranges = reader.required(*object, "random", "ranges");
  reader.require_object(ranges, "random.ranges");
  if (ranges.empty()) reader.fail("random.ranges", "has no quantities");
  for (const auto& [key, value] : ranges.items())
    sample.ranges.push_back(read_range(reader, key, value, member_path("random.ranges", key)));
  return sample;
}

Integrator read_integrator(const Reader& reader, const Json& value, const std::string& field) {
  const std::string name = reader.text(value, field);
  for (Integrator integrator : {Integrator::erk, Integrator::ida})
    if (name == to_string(integrator)) return integrator;
  reader.fail(field, concat({"'", name, "' is not 'erk' or 'ida'"}));
}

void read_simulation(const Reader& reader, const Json& document, StudyDescription& d) {
  for (auto [key, target] : {std::pair{"duration", &d.duration}, std::pair{"output_step", &d.output_step},
                             std::pair{"fall_limit", &d.fall_limit}, std::pair{"rtol", &d.rtol},
                             std::pair{"atol", &d.atol}})
    reader.optional_number(document, "", key, *target);
  reader.optional(document, "", "integrator", d.integrator,
                  [&](const Json& v, const std::string& f) { return read_integrator(reader, v, f); });
  reader.optional(document, "", "max_steps", d.max_steps,
                  [&](const Json& v, const std::string& f) { return reader.integer<long>(v, f); });
}

OutcomeRules read_outcome(const Reader& reader, const Json& document) {
  OutcomeRules rules;
  const Json* object = Reader::find(document, "outcome");
  if (!object) return rules;
  reader.require_object(*object, "outcome");
  reader.check_keys(*object, "outcome", {"lean", "steer", "lean_rate", "steer_rate", "hold"});
  for (auto [key, target] : {std::pair{"lean", &rules.lean}, std::pair{"steer", &rules.steer},
                             std::pair{"lean_rate", &rules.lean_rate}, std::pair{"steer_rate", &rules.steer_rate},
                             std::pair{"hold", &rules.hold}})
    reader.optional_number(*object, "outcome", key, *target);
  return rules;
}

StartQuantity read_push(const Reader& reader, const Json& value, const std::string& field) {
  const std::string name = reader.text(value, field);
  const std::optional<StartQuantity> push = start_quantity_from_string(name);
  if (!push || std::find(kPushes.begin(), kPushes.end(), *push) == kPushes.end())
    reader.fail(field, concat({"'", name, "' is not one of ", quantity_names(kPushes)}));
  return *push;
}

std::optional<BoundarySearch> read_boundary(const Reader& reader, const Json& document) {
  const Json* object = Reader::find(document, "boundary");
  if (!object) return std::nullopt;
  reader.require_object(*object, "boundary");
  reader.check_keys(*object, "boundary", {"push", "speeds", "max", "tolerance"});
  BoundarySearch search;
  reader.optional(*object, "boundary", "push", search.push,
                  [&](const Json& v, const std::string& f) { return read_push(reader, v, f); });
  search.speeds = reader.values(reader.required(*object, "boundary", "speeds"), "boundary.speeds");
  reader.optional_number(*object, "boundary", "max", search.max);
  reader.optional_number(*object, "boundary", "tolerance", search.tolerance);
  return search;
}

// ---------------------------------------------------------------------------------------
// Validation

struct Checker {
  const StudyDescription& d;
  const std::string& source;

  void require(bool rule_holds, std::string_view field, std::string_view rule) const {
    if (!rule_holds) fail(source, field, rule);
  }
  void require_finite(double value, std::string_view field) const {
    require(std::isfinite(value), field, "not a finite number");
  }
  void require_positive(double value, std::string_view field) const {
    require_finite(value, field);
    require(value > 0.0, field, concat({"must be positive, not ", format_short(value)}));
  }
  void require_inside_fall_limit(double lean, std::string_view field) const {
    require(std::abs(lean) < d.fall_limit, field,
            concat({"|lean| must be below fall_limit = ", format_short(d.fall_limit), ", not ",
                    format_short(lean)}));
  }

  void bicycles() const {
    require(!d.bicycles.empty(), "bicycle", "needs at least one bicycle");
    require(d.bicycles.size() <= kMaxBicycles, "bicycle", "more than 10,000 bicycles");
    for (std::size_t i = 0; i < d.bicycles.size(); ++i) bicycle(i);
  }

  void bicycle(std::size_t i) const {
    const std::string field = element_path("bicycle", i);
    const std::string& name = d.bicycles[i].name;
    require(!name.empty(), member_path(field, "name"), "must not be empty");
    // Names head every report and enter the canonical JSON: one line of UTF-8.
    require(printable(name) == name, member_path(field, "name"), "must be UTF-8 text without control characters");
    for (std::size_t j = 0; j < i; ++j)
      require(d.bicycles[j].name != name, member_path(field, "name"),
              concat({"'", name, "' is already the name of ", element_path("bicycle", j)}));
    try {
      whipple::validate(d.bicycles[i], concat({source, ": ", field}));
    } catch (const ParameterError& error) {
      throw StudyDescriptionError(error.what());
    }
  }

  /// The options as SimulationOptions::validate sees them; its message names its field as
  /// the description does ("simulation option rtol = ...: must lie in ...").
  void simulation() const {
    for (auto [key, value] : {std::pair{"duration", d.duration}, std::pair{"output_step", d.output_step},
                              std::pair{"fall_limit", d.fall_limit}, std::pair{"rtol", d.rtol},
                              std::pair{"atol", d.atol}})
      require_finite(value, key);
    for (StartQuantity quantity : kQuantities)
      require_finite(value_of(d.start, quantity), member_path("start", to_string(quantity)));
    SimulationOptions options = shared_simulation_options(d);
    options.initial = d.start;
    try {
      options.validate();
    } catch (const InputError& error) {
      option_failed(error.what());
    }
  }

  [[noreturn]] void option_failed(const std::string& message) const {
    constexpr std::string_view prefix = "simulation option ";
    const std::size_t equals = message.find(" = ");
    const std::size_t colon = equals == std::string::npos ? equals : message.find(": ", equals);
    if (!message.starts_with(prefix) || colon == std::string::npos) fail(source, "simulation options", message);
    std::string field = message.substr(prefix.size(), equals - prefix.size());
    if (field == "initial lean phi") field = "start.lean";
    fail(source, field, std::string_view(message).substr(colon + 2));
  }

  void starts() const {
    require(d.grid.empty() || !d.random, "random", "a study has a grid or a random sample, not both");
    std::vector<StartQuantity> seen;
    for (const GridAxis& axis : d.grid) grid_axis(axis, seen);
    if (d.random) random(*d.random);
  }

  void distinct(StartQuantity quantity, std::vector<StartQuantity>& seen, std::string_view field) const {
    require(std::find(seen.begin(), seen.end(), quantity) == seen.end(), field, "repeats a quantity");
    seen.push_back(quantity);
  }

  void grid_axis(const GridAxis& axis, std::vector<StartQuantity>& seen) const {
    const std::string field = member_path("grid", to_string(axis.quantity));
    distinct(axis.quantity, seen, field);
    require(!axis.values.empty(), field, "has no values");
    for (std::size_t i = 0; i < axis.values.size(); ++i) {
      require_finite(axis.values[i], element_path(field, i));
      if (axis.quantity == StartQuantity::lean) require_inside_fall_limit(axis.values[i], element_path(field, i));
    }
  }

  void random(const RandomSample& sample) const {
    require(sample.count >= 1, "random.count", concat({"must be at least 1, not ", std::to_string(sample.count)}));
    require(!sample.ranges.empty(), "random.ranges", "has no quantities");
    std::vector<StartQuantity> seen;
    for (const SampleRange& range : sample.ranges) {
      const std::string field = member_path("random.ranges", to_string(range.quantity));
      distinct(range.quantity, seen, field);
      require_finite(range.min, element_path(field, 0));
      require_finite(range.max, element_path(field, 1));
      require(range.min <= range.max, field, "min must not exceed max");
      // std::uniform_real_distribution needs max - min to be a double.
      require(std::isfinite(range.max - range.min), field, "is wider than the range of a double");
      if (range.quantity == StartQuantity::lean) {
        require_inside_fall_limit(range.min, element_path(field, 0));
        require_inside_fall_limit(range.max, element_path(field, 1));
      }
    }
  }

  void counts() const {
    const std::string_view field = d.random ? "random.count" : "grid";
    require(d.run_count() <= kMaxRuns, field, "gives more than 100,000,000 runs (bicycles times starts)");
    require(d.boundary_count() <= kMaxRuns, "boundary.speeds",
            "gives more than 100,000,000 searches (bicycles times speeds)");
  }

  void outcome() const {
    for (auto [key, value] : {std::pair{"outcome.lean", d.rules.lean}, std::pair{"outcome.steer", d.rules.steer},
                              std::pair{"outcome.lean_rate", d.rules.lean_rate},
                              std::pair{"outcome.steer_rate", d.rules.steer_rate}})
      require_positive(value, key);
    require_finite(d.rules.hold, "outcome.hold");
    require(d.rules.hold > 0.0 && d.rules.hold <= d.duration, "outcome.hold",
            concat({"must be in (0, duration = ", format_short(d.duration), "], not ", format_short(d.rules.hold)}));
  }

  void boundary() const {
    if (!d.boundary) return;
    const BoundarySearch& search = *d.boundary;
    require(std::find(kPushes.begin(), kPushes.end(), search.push) != kPushes.end(), "boundary.push",
            concat({"must be one of ", quantity_names(kPushes), ", not ", to_string(search.push)}));
    require(!search.speeds.empty(), "boundary.speeds", "has no values");
    for (std::size_t i = 0; i < search.speeds.size(); ++i)
      require_finite(search.speeds[i], element_path("boundary.speeds", i));
    require_positive(search.max, "boundary.max");
    // The push replaces the start's lean: every push tried must start inside the fall limit.
    if (search.push == StartQuantity::lean) require_inside_fall_limit(search.max, "boundary.max");
    require_finite(search.tolerance, "boundary.tolerance");
    require(search.tolerance > 0.0 && search.tolerance < search.max, "boundary.tolerance",
            concat({"must be in (0, max = ", format_short(search.max), "), not ", format_short(search.tolerance)}));
  }
};

// ---------------------------------------------------------------------------------------
// Counting, without overflow

long saturated(std::size_t n) {
  return n > static_cast<std::size_t>(std::numeric_limits<long>::max()) ? std::numeric_limits<long>::max()
                                                                        : static_cast<long>(n);
}

/// a * b for a, b >= 0, held at the largest long where it would overflow.
long saturating_product(long a, long b) {
  if (a == 0 || b == 0) return 0;
  if (a > std::numeric_limits<long>::max() / b) return std::numeric_limits<long>::max();
  return a * b;
}

// ---------------------------------------------------------------------------------------
// The canonical JSON

Json bicycle_json(const ParameterSet& bicycle) {
  std::ostringstream out;
  write_parameters_json(out, bicycle);
  return Json::parse(out.str());
}

Json start_json(const InitialConditions& start) {
  Json object = Json::object();
  for (StartQuantity quantity : kQuantities) object[to_string(quantity)] = value_of(start, quantity);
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

Json outcome_json(const OutcomeRules& rules) {
  return {{"lean", rules.lean},           {"steer", rules.steer}, {"lean_rate", rules.lean_rate},
          {"steer_rate", rules.steer_rate}, {"hold", rules.hold}};
}

Json boundary_json(const std::optional<BoundarySearch>& search) {
  if (!search) return nullptr;
  return {{"push", to_string(search->push)},
          {"speeds", search->speeds},
          {"max", search->max},
          {"tolerance", search->tolerance}};
}

std::string read_description_file(const std::filesystem::path& path, const std::string& source) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (status.type() == std::filesystem::file_type::not_found) fail(source, "", "no such file");
  if (error) fail(source, "", concat({"cannot be read (", error.message(), ")"}));
  if (std::filesystem::is_directory(status)) fail(source, "", "is a folder, not a description file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(source, "", "cannot be opened for reading");
  std::string text(kMaxDescriptionBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) fail(source, "", "cannot be read");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxDescriptionBytes) fail(source, "", "larger than 1 MiB, the most a description may be");
  return text;
}

}  // namespace

SimulationOptions shared_simulation_options(const StudyDescription& description) {
  SimulationOptions options;
  options.duration = description.duration;
  options.output_step = description.output_step;
  options.fall_limit = description.fall_limit;
  options.integrator = description.integrator;
  options.rtol = description.rtol;
  options.atol = description.atol;
  options.max_steps = description.max_steps;
  return options;
}

long StudyDescription::run_count() const {
  long per_bicycle = 0;
  if (random) {
    per_bicycle = std::max(random->count, 0L);
  } else if (!grid.empty()) {
    per_bicycle = 1;
    for (const GridAxis& axis : grid) per_bicycle = saturating_product(per_bicycle, saturated(axis.values.size()));
  }
  return saturating_product(saturated(bicycles.size()), per_bicycle);
}

long StudyDescription::boundary_count() const {
  if (!boundary) return 0;
  return saturating_product(saturated(bicycles.size()), saturated(boundary->speeds.size()));
}

StudyDescription parse_study_description(std::string_view text, const std::string& source,
                                         const std::filesystem::path& base_dir) {
  const Json document = parse_document(text, source);
  const Reader reader{source, base_dir};
  reader.check_keys(document, "",
                    {"bicycle", "bicycles", "vary", "start", "grid", "random", "duration", "output_step",
                     "fall_limit", "integrator", "rtol", "atol", "max_steps", "outcome", "boundary"});
  StudyDescription description;
  description.bicycles = read_bicycles(reader, document);
  apply_vary(reader, document, description.bicycles);
  description.start = read_start(reader, document);
  description.grid = read_grid(reader, document);
  description.random = read_random(reader, document);
  read_simulation(reader, document, description);
  description.rules = read_outcome(reader, document);
  description.boundary = read_boundary(reader, document);
  validate(description, source);
  return description;
}

StudyDescription read_study_description(const std::filesystem::path& path) {
  const std::string source = path.string();
  return parse_study_description(read_description_file(path, source), source, path.parent_path());
}

void validate(const StudyDescription& description, const std::string& source) {
  const Checker checker{description, source};
  checker.bicycles();
  checker.simulation();
  checker.starts();
  checker.outcome();
  checker.boundary();
  checker.counts();
}

std::string canonical_json(const StudyDescription& description) {
  Json document = Json::object();
  Json& bicycles = document["bicycles"] = Json::array();
  for (const ParameterSet& bicycle : description.bicycles) bicycles.push_back(bicycle_json(bicycle));
  document["start"] = start_json(description.start);
  if (description.random) document["random"] = random_json(*description.random);
  else if (!description.grid.empty()) document["grid"] = grid_json(description.grid);
  document["duration"] = description.duration;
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
  "duration": 10,        // each run's length [s]
  "output_step": 0.01,   // between the samples the outcome rules read [s]
  "fall_limit": 1.2,     // |lean| that ends a run "fell" [rad], in (0, pi/2)
  "integrator": "erk",   // "erk" (explicit Runge-Kutta, faster) or "ida" (BDF on the DAE)
  "rtol": 1e-8,          // relative tolerance, in [1e-14, 0.1]
  "atol": 1e-10,         // absolute tolerance [m, rad, m/s, rad/s], > 0
  "max_steps": 1000000,  // integrator steps after which a run ends "failed"
  // A run is upright when all four stay below their thresholds for the last `hold` seconds.
  "outcome": {
    "lean": 0.01,        // [rad]
    "steer": 0.01,       // [rad]
    "lean_rate": 0.01,   // [rad/s]
    "steer_rate": 0.01,  // [rad/s]
    "hold": 1            // [s], in (0, duration]
  },
  // At each speed, the largest push of "push" (replacing the start's value) that still comes
  // back upright, by bisection on [0, max] down to tolerance. Leave out for no search.
  "boundary": {
    "push": "lean_rate",  // lean, steer, lean_rate or steer_rate
    "speeds": "1:10:0.5", // [m/s]
    "max": 4,             // the largest push tried [unit of push]
    "tolerance": 1e-3     // the bracket's width at the end [unit of push], in (0, max)
  }
}
)";
}

}  // namespace whipple::study
