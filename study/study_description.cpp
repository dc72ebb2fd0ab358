#include "whipple/study/study_description.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "description_text.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/json_path_watch.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/value_range.hpp"
#include "whipple/core/load_bicycle.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_fields.hpp"
#include "whipple/core/parameters_json.hpp"
#include "whipple/core/validate_parameters.hpp"

namespace whipple::study {

using namespace detail;

namespace {

constexpr std::size_t kMaxDescriptionBytes = 1 << 20;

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

  [[noreturn]] void fail(std::string_view field, std::string_view rule) const { detail::fail(source, field, rule); }

  [[noreturn]] void wrong_type(const Json& value, std::string_view field, std::string_view expected) const {
    fail(field, concat({"must be ", expected, ", not ", value.type_name()}));
  }

  void require_object(const Json& value, std::string_view field) const {
    if (!value.is_object()) wrong_type(value, field, "an object");
  }

  /// The keys of `object` must be among `known`.
  void check_keys(const Json& object, std::string_view field, std::initializer_list<std::string_view> known) const {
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

  bool boolean(const Json& value, std::string_view field) const {
    if (!value.is_boolean()) wrong_type(value, field, "true or false");
    return value.get<bool>();
  }

  std::string text(const Json& value, std::string_view field) const {
    if (!value.is_string()) wrong_type(value, field, "a string");
    return value.get<std::string>();
  }

  StartQuantity quantity(std::string_view name, std::string_view field) const {
    const std::optional<StartQuantity> quantity = start_quantity_from_string(std::string(name));
    if (!quantity) fail(field, concat({"unknown key; expected one of: ", quantity_names(kStartQuantities)}));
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
  void optional(const Json& object, std::string_view parent, std::string_view key, T& target, Read read) const {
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

/// A bicycle as load_bicycle takes it (a built-in name, a measured bicycle of whipple's data by
/// name, or a parameter file), a relative path relative to the description's folder.
ParameterSet load_named_bicycle(const Reader& reader, const std::string& spec, const std::string& field,
                                const ValidationOptions& options) {
  std::filesystem::path path(spec);
  if ((path.extension() == ".json" || path.extension() == ".txt") && path.is_relative()) path = reader.base_dir / path;
  try {
    return load_bicycle(path.string(), options);
  } catch (const ParameterError& error) {
    if (error.rule() == ParameterRule::unknown_bicycle)
      reader.fail(field, concat({"'", spec, "' is not a bicycle: ", error.detail()}));
    throw with_waiver_hint(error);
  }
}

/// {"name": ..., "parameters": {...}} in the parameter JSON format.
ParameterSet inline_bicycle(const Reader& reader, const Json& entry, const std::string& field,
                            const ValidationOptions& options) {
  if (!entry.contains("name")) reader.fail(member_path(field, "name"), "missing; an inline bicycle needs a name");
  std::istringstream in(entry.dump());
  try {
    return read_parameters_json(in, concat({reader.source, ": ", field}), "", options);
  } catch (const ParameterError& error) {
    throw with_waiver_hint(error);
  }
}

ParameterSet bicycle_entry(const Reader& reader, const Json& entry, const std::string& field,
                           const ValidationOptions& options) {
  if (entry.is_string()) return load_named_bicycle(reader, entry.get<std::string>(), field, options);
  if (entry.is_object()) return inline_bicycle(reader, entry, field, options);
  reader.wrong_type(entry, field, "a bicycle name, a parameter file or an inline bicycle object");
}

/// "bicycle", or its canonical spelling "bicycles": one entry or a list of them.
std::vector<ParameterSet> read_bicycles(const Reader& reader, const Json& document, const ValidationOptions& options) {
  const Json* singular = Reader::find(document, "bicycle");
  const Json* plural = Reader::find(document, "bicycles");
  if (singular && plural) reader.fail("bicycles", "give \"bicycle\" or \"bicycles\", not both");
  const std::string field = plural ? "bicycles" : "bicycle";
  const Json* value = plural ? plural : singular;
  if (!value) return {load_bicycle("benchmark")};
  if (!value->is_array()) return {bicycle_entry(reader, *value, field, options)};
  std::vector<ParameterSet> bicycles;
  for (std::size_t i = 0; i < value->size(); ++i)
    bicycles.push_back(bicycle_entry(reader, (*value)[i], element_path(field, i), options));
  return bicycles;
}

/// A copy of `base` with `field` set to `value`, named "<name> <field>=<value>".
ParameterSet varied_copy(const Reader& reader, const ParameterSet& base, const ParameterField& field, double value,
                         const std::string& path, const ValidationOptions& options) {
  ParameterSet copy = base;
  copy.values.*field.member = value;
  copy.name = concat({base.name, " ", field.name, "=", format_short(value)});
  try {
    whipple::validate(copy, concat({reader.source, ": ", path}), options);
  } catch (const ParameterError& error) {
    throw StudyDescriptionError(with_waiver_hint(error).what());
  }
  return copy;
}

/// "vary": the one bicycle replaced by its copies with one parameter set to each value.
void apply_vary(const Reader& reader, const Json& document, const ValidationOptions& options,
                std::vector<ParameterSet>& bicycles) {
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
    copies.push_back(varied_copy(reader, bicycles.front(), *field, values[i], path, options));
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

SampleRange read_range(const Reader& reader, const std::string& key, const Json& value, const std::string& field) {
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
  for (auto [key, target] :
       {std::pair{"max_duration", &d.max_duration}, std::pair{"output_step", &d.output_step},
        std::pair{"fall_limit", &d.fall_limit}, std::pair{"rtol", &d.rtol}, std::pair{"atol", &d.atol}})
    reader.optional_number(document, "", key, *target);
  reader.optional(document, "", "integrator", d.integrator,
                  [&](const Json& v, const std::string& f) { return read_integrator(reader, v, f); });
  reader.optional(document, "", "max_steps", d.max_steps,
                  [&](const Json& v, const std::string& f) { return reader.integer<long>(v, f); });
}

// The rules before runs were decided as they went: thresholds held at the end of a run of a
// fixed duration, which measured the duration as much as the bicycle (docs/studies.md,
// "Outcomes"). A description written for them is refused, saying why.
constexpr const char* kFixedDurationRules =
    "belongs to the fixed-duration outcome rules, which are gone: a run now goes on until its outcome is "
    "decided, up to max_duration (docs/studies.md, \"Outcomes\")";

FateRules read_outcome(const Reader& reader, const Json& document) {
  FateRules rules;
  const Json* object = Reader::find(document, "outcome");
  if (!object) return rules;
  reader.require_object(*object, "outcome");
  for (const char* old : {"lean", "steer", "lean_rate", "steer_rate", "hold"})
    if (object->contains(old)) reader.fail(member_path("outcome", old), kFixedDurationRules);
  reader.check_keys(*object, "outcome", {"safety", "weave_tolerance", "steady_rate", "steady_hold"});
  for (auto [key, target] :
       {std::pair{"safety", &rules.safety}, std::pair{"weave_tolerance", &rules.weave_tolerance},
        std::pair{"steady_rate", &rules.steady_rate}, std::pair{"steady_hold", &rules.steady_hold}})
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
  reader.check_keys(*object, "boundary", {"push", "speeds", "max", "tolerance", "scan"});
  BoundarySearch search;
  reader.optional(*object, "boundary", "push", search.push,
                  [&](const Json& v, const std::string& f) { return read_push(reader, v, f); });
  search.speeds = reader.values(reader.required(*object, "boundary", "speeds"), "boundary.speeds");
  reader.optional_number(*object, "boundary", "max", search.max);
  reader.optional_number(*object, "boundary", "tolerance", search.tolerance);
  reader.optional(*object, "boundary", "scan", search.scan,
                  [&](const Json& v, const std::string& f) { return reader.integer<long>(v, f); });
  return search;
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

StudyDescription parse_study_description(std::string_view text, const std::string& source,
                                         const std::filesystem::path& base_dir) {
  const Json document = parse_document(text, source);
  const Reader reader{source, base_dir};
  if (Reader::find(document, "duration")) reader.fail("duration", kFixedDurationRules);
  reader.check_keys(
      document, "",
      {"bicycle", "bicycles", "accept_measured_inertia", "vary", "start", "grid", "random", "max_duration",
       "output_step", "fall_limit", "integrator", "rtol", "atol", "max_steps", "outcome", "boundary"});
  StudyDescription description;
  reader.optional(document, "", "accept_measured_inertia", description.accept_measured_inertia,
                  [&](const Json& v, const std::string& f) { return reader.boolean(v, f); });
  const ValidationOptions options = bicycle_validation(description);
  description.bicycles = read_bicycles(reader, document, options);
  apply_vary(reader, document, options, description.bicycles);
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

}  // namespace whipple::study
