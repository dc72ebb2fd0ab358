#include "whipple/core/parameters_json.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <istream>
#include <optional>
#include <ostream>
#include <vector>

#include <nlohmann/json.hpp>

#include "parameter_collector.hpp"
#include "whipple/common/json_path_watch.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/printable_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_file.hpp"

namespace whipple {

namespace {

using nlohmann::json;

/// Fields named as this reader names them elsewhere: "c.value", not "parameters.c.value".
std::string field_of(std::string path) {
  if (path.starts_with("parameters.")) path.erase(0, std::string_view("parameters.").size());
  return path;
}

std::string_view type_of(const json& value) { return value.type_name(); }

double number(const json& value, const std::string& source, const std::string& field, std::string_view what) {
  if (!value.is_number())
    throw ParameterError(source, field, ParameterRule::wrong_type,
                         std::string(what) + " must be a number, not " + std::string(type_of(value)));
  return value.get<double>();
}

// The keys of `object` must be among `allowed`.
void check_keys(const json& object, const std::vector<std::string_view>& allowed, const std::string& source,
                std::string_view where) {
  for (const auto& [key, value] : object.items())
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      throw ParameterError(source, std::string(where) + key, ParameterRule::unknown_field,
                           ParameterCollector::suggestion(key, allowed));
}

void add_parameter(ParameterCollector& collector, const std::string& key, const json& entry,
                   const std::string& source) {
  if (!entry.is_object()) {
    collector.add(key, number(entry, source, key, "value"), std::nullopt, std::nullopt);
    return;
  }
  check_keys(entry, {"value", "uncertainty"}, source, key + ".");
  if (!entry.contains("value")) throw ParameterError(source, key + ".value", ParameterRule::missing_field);
  std::optional<double> sigma;
  if (entry.contains("uncertainty")) sigma = number(entry["uncertainty"], source, key, "uncertainty");
  collector.add(key, number(entry["value"], source, key, "value"), sigma, std::nullopt);
}

}  // namespace

ParameterSet read_parameters_json(std::istream& in, std::string_view source, std::string default_name,
                                  const ValidationOptions& options) {
  const std::string where(source);
  const std::string text = read_parameter_text(in, where);
  JsonPathWatch<json> watch;
  json document;
  try {
    document = json::parse(text, std::ref(watch));
  } catch (const json::parse_error& error) {
    throw ParameterError(where, "", ParameterRule::malformed_json, error.what());
  } catch (const json::out_of_range& error) {  // a number beyond the range of a double (406)
    throw ParameterError(where, field_of(watch.path()), ParameterRule::out_of_range, error.what());
  }
  if (watch.repeated()) throw ParameterError(where, field_of(*watch.repeated()), ParameterRule::repeated_field);
  if (!document.is_object())
    throw ParameterError(where, "", ParameterRule::wrong_type,
                         "the document must be an object, not " + std::string(type_of(document)));
  check_keys(document, {"name", "parameters"}, where, "");

  std::string name = std::move(default_name);
  if (document.contains("name")) {
    if (!document["name"].is_string())
      throw ParameterError(where, "name", ParameterRule::wrong_type,
                           "must be a string, not " + std::string(type_of(document["name"])));
    name = document["name"].get<std::string>();
    // The name heads the text format's first line and every report: one printable line.
    if (printable(name) != name)
      throw ParameterError(where, "name", ParameterRule::not_text, "control characters in the name");
  }
  if (!document.contains("parameters")) throw ParameterError(where, "parameters", ParameterRule::missing_field);
  const json& parameters = document["parameters"];
  if (!parameters.is_object())
    throw ParameterError(where, "parameters", ParameterRule::wrong_type,
                         "must be an object, not " + std::string(type_of(parameters)));

  ParameterCollector collector(where, options);
  for (const auto& [key, entry] : parameters.items()) add_parameter(collector, key, entry, where);
  return collector.finish(std::move(name));
}

ParameterSet read_parameters_json_file(const std::filesystem::path& path, const ValidationOptions& options) {
  std::ifstream in = open_for_reading(path);
  return read_parameters_json(in, path.string(), path.stem().string(), options);
}

namespace {
/// 17 significant digits; -0 as "-0.0", since the parser reads "-0" as the integer 0.
std::string json_number(double x) { return x == 0.0 && std::signbit(x) ? "-0.0" : format_exact(x); }
}  // namespace

void write_parameters_json(std::ostream& out, const ParameterSet& set) {
  // Numbers are written by hand: nlohmann::json prints the shortest round-trip form, and
  // the project's files carry 17 significant digits. json only escapes the name.
  out << "{\n  \"name\": " << json(set.name).dump() << ",\n  \"parameters\": {";
  const char* separator = "\n";
  for (const ParameterField& field : kParameterFields) {
    out << separator << "    \"" << field.name << "\": ";
    const std::string value = json_number(set.values.*field.member);
    if (const std::optional<double> sigma = set.uncertainty(field.member))
      out << "{\"value\": " << value << ", \"uncertainty\": " << json_number(*sigma) << "}";
    else
      out << value;
    separator = ",\n";
  }
  out << "\n  }\n}\n";
}

void write_parameters_json_file(const std::filesystem::path& path, const ParameterSet& set) {
  write_file(path, [&](std::ostream& out) { write_parameters_json(out, set); });
}

}  // namespace whipple
