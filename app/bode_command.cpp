#include "bode_command.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <complex>
#include <memory>

#include "bicycle_loading.hpp"
#include "cli_options.hpp"
#include "figure_output.hpp"
#include "speed_list.hpp"
#include "text_format.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/output/bode_json.hpp"

namespace whipple::app {
namespace {

constexpr long kMaxFrequencies = 1'000'000;

std::string roots_text(const std::vector<std::complex<double>>& roots) {
  if (roots.empty()) return " none";
  std::string out;
  for (const std::complex<double>& z : roots) {
    char cell[80];
    std::snprintf(cell, sizeof cell, " %.15g%+.15gi", z.real(), z.imag());
    out += cell;
  }
  return out;
}

std::string coefficients_text(const std::vector<double>& p) {
  std::string out;
  for (double c : p) out += concat({" ", text_number(c)});
  return out;
}

// omega, then the magnitude at each speed, then the phase at each speed.
CsvTable bode_table(const std::vector<double>& frequencies, const std::vector<BodeAnalysis>& analyses) {
  CsvTable table;
  table.header = {"omega [rad/s]"};
  for (const char* part : {"magnitude", "phase"})
    for (const BodeAnalysis& a : analyses)
      table.header.push_back(concat(
          {part, " at v = ", text_number(a.v), " m/s [", std::string_view(part) == "magnitude" ? "dB" : "deg", "]"}));
  for (std::size_t k = 0; k < frequencies.size(); ++k) {
    std::vector<double> row{frequencies[k]};
    for (const BodeAnalysis& a : analyses) row.push_back(a.response.magnitude_db[k]);
    for (const BodeAnalysis& a : analyses) row.push_back(a.response.phase_deg[k]);
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string bode_text(const std::string& bicycle, const BodeOptions& options,
                      const std::vector<BodeAnalysis>& analyses) {
  std::string out =
      concat({"bicycle: ", bicycle, "\ntransfer function ", to_string(options.input), " -> ", to_string(options.output),
              " of (5.3), H(s) = N(s) / D(s), coefficients from the highest power of s\n"});
  for (const BodeAnalysis& a : analyses) {
    out += concat({"v = ", text_number(a.v), " m/s\n  numerator:  ", coefficients_text(a.h.numerator),
                   "\n  denominator:", coefficients_text(a.h.denominator), "\n  zeros [1/s]:", roots_text(a.zeros),
                   "\n  poles [1/s]:", roots_text(a.poles), "\n"});
  }
  const CsvTable table = bode_table(options.frequencies, analyses);
  char cell[64];
  for (const std::string& name : table.header) {
    std::snprintf(cell, sizeof cell, "%-28s", name.c_str());
    out += cell;
  }
  out += "\n";
  for (const std::vector<double>& row : table.rows) {
    for (double x : row) {
      std::snprintf(cell, sizeof cell, "%-28.15g", x);
      out += cell;
    }
    out += "\n";
  }
  return out;
}

std::vector<std::string> draw_bode_figure(const BodeOptions& options, const std::string& bicycle,
                                          const std::vector<BodeAnalysis>& analyses) {
  const std::filesystem::path python = find_python(options.python);
  const std::filesystem::path directory(options.figure);
  create_figure_directory(directory, "bode --figure");
  const std::string stem = concat({"bode_", to_string(options.input), "_", to_string(options.output)});
  write_csv(directory / (stem + ".csv"), bode_table(options.frequencies, analyses));
  const FigureSpec figure{"bode",
                          stem,
                          concat({bicycle, ": ", to_string(options.input), " -> ", to_string(options.output)}),
                          {stem + ".csv"},
                          ""};
  return draw_figures_into(directory, {figure}, python);
}

}  // namespace

std::vector<double> parse_frequency_range(const std::string& text) {
  const std::size_t first = text.find(':');
  const std::size_t second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos)
    throw UsageError(concat({"--frequencies: '", text, "' is not A:B:N (from A to B [rad/s], N log-spaced values)"}));
  const double a = parse_number(std::string_view(text).substr(0, first), "--frequencies: A");
  const double b = parse_number(std::string_view(text).substr(first + 1, second - first - 1), "--frequencies: B");
  const std::string_view count = std::string_view(text).substr(second + 1);
  long n = 0;
  const auto [stop, error] = std::from_chars(count.data(), count.data() + count.size(), n);
  if (error != std::errc() || stop != count.data() + count.size() || n < 2 || n > kMaxFrequencies)
    throw UsageError(
        concat({"--frequencies: N '", count, "' is not an integer from 2 to ", std::to_string(kMaxFrequencies)}));
  if (!(a > 0.0)) throw UsageError(concat({"--frequencies: A = ", text_number(a), " rad/s is not positive"}));
  if (!(b > a))
    throw UsageError(concat({"--frequencies: B = ", text_number(b), " rad/s is not above A = ", text_number(a),
                             " rad/s: the frequencies must increase"}));
  return log_spaced(a, b, static_cast<std::size_t>(n));
}

std::string bode_command(const BodeOptions& options) {
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const LinearModel model = linear_model(bicycle.values);
  std::vector<BodeAnalysis> analyses;
  for (double v : options.speeds)
    analyses.push_back(bode_analysis(model, v, bicycle.values.g, options.input, options.output, options.frequencies));
  std::vector<std::string> figures;
  if (!options.figure.empty()) figures = draw_bode_figure(options, bicycle.name, analyses);
  switch (options.format) {
    case OutputFormat::json: {
      output::Json document =
          output::bode_json(bicycle.name, options.input, options.output, options.frequencies, analyses);
      if (!options.figure.empty()) document["figures"] = figures;
      return output::to_json_text(document);
    }
    case OutputFormat::csv:
      return csv_text(bode_table(options.frequencies, analyses));
    case OutputFormat::text:
      break;
  }
  return bode_text(bicycle.name, options, analyses) + figures_text(figures);
}

void add_bode_command(CLI::App& app, ChosenCommand& chosen) {
  auto options = std::make_shared<BodeOptions>();
  BodeOptions& bode = *options;
  bode.frequencies = default_bode_frequencies();
  auto* command = app.add_subcommand(
      "bode", "the transfer function of (5.3) from a torque to lean or steer: polynomials, zeros, poles, Bode diagram");
  add_bicycle_option(command, bode.bicycle, bode.accept_measured_inertia);
  command->add_option_function<std::string>(
      "--speed", [&bode](const std::string& text) { bode.speeds = parse_speed_list(text, "--speed"); },
      "forward speed v [m/s], or several: V1,V2,...");
  command
      ->add_option_function<std::string>(
          "--input",
          [&bode](const std::string& text) {
            const auto input = torque_input_from(text);
            if (!input) throw UsageError(concat({"--input: '", text, "' is not T_phi or T_delta"}));
            bode.input = *input;
          },
          "the torque: T_phi or T_delta")
      ->default_str("T_delta");
  command
      ->add_option_function<std::string>(
          "--output",
          [&bode](const std::string& text) {
            const auto output = response_output_from(text);
            if (!output) throw UsageError(concat({"--output: '", text, "' is not phi, delta, phi_dot or delta_dot"}));
            bode.output = *output;
          },
          "the response: phi, delta, phi_dot or delta_dot")
      ->default_str("phi");
  command
      ->add_option_function<std::string>(
          "--frequencies", [&bode](const std::string& text) { bode.frequencies = parse_frequency_range(text); },
          "A:B:N: N frequencies log-spaced from A to B [rad/s]")
      ->default_str("0.1:100:200");
  add_format_flags(command, bode.format, true);
  add_figure_option(command, bode.figure, bode.python,
                    "draw the Bode diagram into DIR (PNG and SVG, with the CSV behind them)");
  command->callback([options, &chosen] {
    if (options->speeds.empty()) throw CLI::ValidationError("bode", "give --speed V or --speed V1,V2,...");
    chosen.run = [options] { return CommandOutput(bode_command(*options)); };
  });
}

}  // namespace whipple::app
