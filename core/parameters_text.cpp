#include "whipple/core/parameters_text.hpp"

#include <fstream>
#include <istream>
#include <optional>
#include <ostream>
#include <sstream>

#include "parameter_collector.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/parameter_error.hpp"
#include "whipple/core/parameter_file.hpp"

namespace whipple {

namespace {

constexpr std::string_view kBlank = " \t\r\f\v";
constexpr std::string_view kPlusMinus = "+/-";

std::string_view trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(kBlank);
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(kBlank) - first + 1);
}

// One number of a line; `what` says which ("value" or "uncertainty") in the message.
double number(std::string_view token, std::string_view what, std::string_view name, const std::string& source,
              std::size_t line) {
  if (const std::optional<double> value = parse_number(token)) return *value;
  throw ParameterError(source, std::string(name),
                       outside_double_range(token) ? ParameterRule::out_of_range : ParameterRule::malformed_number,
                       std::string(what) + " '" + std::string(token) + "'", line);
}

}  // namespace

ParameterSet read_parameters_text(std::istream& in, std::string_view source, std::string name,
                                  const ValidationOptions& options) {
  const std::string where(source);
  ParameterCollector collector(where, options);
  std::istringstream lines(read_parameter_text(in, where));
  std::string text;
  for (std::size_t line = 1; std::getline(lines, text); ++line) {
    std::string_view content = text;
    content = trim(content.substr(0, content.find('#')));
    if (content.empty()) continue;
    const std::size_t equals = content.find('=');
    const std::string_view key = trim(content.substr(0, equals));
    if (equals == std::string_view::npos || key.empty() || key.find_first_of(kBlank) != std::string_view::npos)
      throw ParameterError(where, "", ParameterRule::malformed_line, "'" + std::string(content) + "'", line);
    const std::string_view rest = trim(content.substr(equals + 1));
    const std::size_t split = rest.find(kPlusMinus);
    const double value = number(trim(rest.substr(0, split)), "value", key, where, line);
    std::optional<double> sigma;
    if (split != std::string_view::npos)
      sigma = number(trim(rest.substr(split + kPlusMinus.size())), "uncertainty", key, where, line);
    collector.add(key, value, sigma, line);
  }
  return collector.finish(std::move(name));
}

ParameterSet read_parameters_text_file(const std::filesystem::path& path, const ValidationOptions& options) {
  std::ifstream in = open_for_reading(path);
  return read_parameters_text(in, path.string(), path.stem().string(), options);
}

void write_parameters_text(std::ostream& out, const ParameterSet& set) {
  out << "# " << set.name << ": Whipple bicycle parameters, SI units (whipple)\n";
  for (const ParameterField& field : kParameterFields) {
    out << field.name << " = " << format_exact(set.values.*field.member);
    if (const std::optional<double> sigma = set.uncertainty(field.member)) out << kPlusMinus << format_exact(*sigma);
    out << '\n';
  }
}

void write_parameters_text_file(const std::filesystem::path& path, const ParameterSet& set) {
  write_file(path, [&](std::ostream& out) { write_parameters_text(out, set); });
}

}  // namespace whipple
