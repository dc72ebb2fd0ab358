#include "uncertainty_commands.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "figure_output.hpp"
#include "text_format.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/csv.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/output/uncertainty_json.hpp"
#include "whipple/uncertainty/first_order.hpp"
#include "whipple/uncertainty/monte_carlo.hpp"
#include "whipple/validation/linear_figures.hpp"

namespace whipple::app {
namespace {

using uncertainty::CriticalSpeedUncertainty;
using uncertainty::EigenUncertaintyAnalysis;
using uncertainty::FirstOrderValue;
using uncertainty::MonteCarloOptions;
using uncertainty::MonteCarloResult;
using uncertainty::SampleStatistics;

// What each critical speed is, as the plain `speeds` prints it.
MonteCarloOptions monte_carlo_options(const UncertaintyOptions& options, std::vector<double> speeds,
                                      bool accept_measured_inertia) {
  MonteCarloOptions out;
  out.samples = *options.samples;
  out.seed = options.seed;
  out.threads = options.threads > 0 ? options.threads
                                    : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 1024);
  out.speeds = std::move(speeds);
  out.validation.accept_measured_inertia = accept_measured_inertia;
  return out;
}

std::string value_text(const std::optional<FirstOrderValue>& x, const char* unit) {
  return x ? uncertain_text(x->value, x->sigma) + unit : std::string("absent");
}

// "mean +/- sd, 95 % interval [low, high] (n sets)".
std::string statistics_text(const SampleStatistics& s, const char* unit) {
  if (s.count == 0) return "absent in every analysed set";
  if (s.count == 1) return text_number(s.mean) + unit + " (1 set: no spread)";
  const bool spread = std::isfinite(s.standard_deviation) && s.standard_deviation > 0.0;
  const auto number = [&](double x) {
    return spread ? fixed_number(x, uncertainty_decimals(s.standard_deviation)) : text_number(x);
  };
  return concat({uncertain_text(s.mean, s.standard_deviation), unit, ", 95 % interval [", number(s.low), ", ",
                 number(s.high), "]", unit, " (", std::to_string(s.count), " sets)"});
}

std::string monte_carlo_heading(const MonteCarloOptions& options, const MonteCarloResult& result) {
  std::string out = concat({"Monte Carlo: ", std::to_string(result.samples), " Gaussian parameter sets (seed ",
                            std::to_string(options.seed), "): ", std::to_string(result.accepted), " accepted, ",
                            std::to_string(result.rejected), " rejected"});
  for (const auto& [rule, count] : result.rejections) out += concat({"; ", std::to_string(count), ": ", rule});
  if (result.failed > 0)
    out += concat({"; ", std::to_string(result.failed), " could not be analysed (the first, set ",
                   std::to_string(result.first_failure_index), ": ", result.first_failure, ")"});
  return out + "\n";
}

std::string first_order_speeds_text(const std::string& name, const CriticalSpeedUncertainty& speeds) {
  std::string out =
      concat({"bicycle: ", name, "\nfirst-order standard uncertainties from the parameters' (taken as independent)\n"});
  const std::optional<FirstOrderValue>* values[] = {&speeds.v_d, &speeds.v_w, &speeds.v_c};
  for (int i = 0; i < 3; ++i)
    out +=
        concat({kCriticalSpeedNames[i], " = ", value_text(*values[i], " m/s"), "   ", kCriticalSpeedMeanings[i], "\n"});
  out += "self-stable range: ";
  if (speeds.v_w && speeds.v_c && speeds.v_w->value < speeds.v_c->value) {
    out += concat({"(", value_text(speeds.v_w, ""), ", ", value_text(speeds.v_c, ""), ") m/s\n"});
  } else {
    out += "absent\n";
  }
  return out;
}

std::string monte_carlo_speeds_text(const std::string& name, const MonteCarloOptions& options,
                                    const MonteCarloResult& result) {
  std::string out = concat({"bicycle: ", name, "\n"}) + monte_carlo_heading(options, result);
  const SampleStatistics* values[] = {&result.v_d, &result.v_w, &result.v_c};
  for (int i = 0; i < 3; ++i)
    out += concat(
        {kCriticalSpeedNames[i], " = ", statistics_text(*values[i], " m/s"), "   ", kCriticalSpeedMeanings[i], "\n"});
  return out;
}

std::string first_order_eigen_csv(const std::vector<EigenUncertaintyAnalysis>& sweep) {
  std::string out = "v [m/s]";
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    out += concat({",re", n, " [1/s],sigma re", n, " [1/s],im", n, " [1/s],sigma im", n, " [1/s],mode", n});
  }
  out += "\n";
  for (const EigenUncertaintyAnalysis& analysis : sweep) {
    out += csv_number(analysis.v);
    for (const uncertainty::EigenvalueUncertainty& e : analysis.pairs)
      out += concat({",", csv_number(e.value.real()), ",", csv_number(e.sigma_real), ",", csv_number(e.value.imag()),
                     ",", csv_number(e.sigma_imag), ",", std::string(to_string(e.mode))});
    out += "\n";
  }
  return out;
}

std::string monte_carlo_eigen_csv(const std::vector<EigenAnalysis>& nominal, const MonteCarloResult& result) {
  std::string out = "v [m/s]";
  for (int k = 1; k <= 4; ++k) {
    const std::string n = std::to_string(k);
    for (const char* part : {"re", "im"})
      out += concat({",", part, n, " [1/s],", part, n, " mean [1/s],", part, n, " sigma [1/s],", part, n,
                     " q2.5 [1/s],", part, n, " q97.5 [1/s]"});
    out += concat({",mode", n});
  }
  out += "\n";
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    out += csv_number(nominal[i].v);
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const std::complex<double> value = nominal[i].pairs[slot].value;
      const uncertainty::EigenvalueStatistics& s = result.eigenvalues[i][slot];
      for (const auto& [x, stats] : {std::pair{value.real(), s.real}, std::pair{value.imag(), s.imag}})
        out += concat({",", csv_number(x), ",", csv_number(stats.mean), ",", csv_number(stats.standard_deviation), ",",
                       csv_number(stats.low), ",", csv_number(stats.high)});
      out += concat({",", std::string(to_string(nominal[i].pairs[slot].mode))});
    }
    out += "\n";
  }
  return out;
}

std::string first_order_eigen_text(const std::string& name, const std::vector<EigenUncertaintyAnalysis>& sweep) {
  std::string out = concat({"bicycle: ", name,
                            "\neigenvalues [1/s] of (6.5) with first-order standard uncertainties, slots tracked "
                            "across speeds\n"});
  for (const EigenUncertaintyAnalysis& analysis : sweep) {
    out += concat({"v = ", text_number(analysis.v), " m/s\n"});
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const uncertainty::EigenvalueUncertainty& e = analysis.pairs[slot];
      char label[40];
      std::snprintf(label, sizeof label, "  lambda%zu  %-9s", slot + 1, std::string(to_string(e.mode)).c_str());
      out += concat({label, "  re ", uncertain_text(e.value.real(), e.sigma_real), "   im ",
                     uncertain_text(e.value.imag(), e.sigma_imag), "\n"});
    }
  }
  return out;
}

std::string monte_carlo_eigen_text(const std::string& name, const std::vector<EigenAnalysis>& nominal,
                                   const MonteCarloOptions& options, const MonteCarloResult& result) {
  std::string out = concat({"bicycle: ", name, "\n"}) + monte_carlo_heading(options, result);
  out += "eigenvalues [1/s] of (6.5) in the tracked slots: mean +/- standard deviation, 95 % interval\n";
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    out += concat({"v = ", text_number(nominal[i].v), " m/s\n"});
    for (std::size_t slot = 0; slot < 4; ++slot) {
      const uncertainty::EigenvalueStatistics& s = result.eigenvalues[i][slot];
      char label[40];
      std::snprintf(label, sizeof label, "  lambda%zu  %-9s", slot + 1,
                    std::string(to_string(nominal[i].pairs[slot].mode)).c_str());
      out += concat({label, "  re ", statistics_text(s.real, ""), "   im ", statistics_text(s.imag, ""),
                     "   modes: weave ", std::to_string(s.modes[0]), ", capsize ", std::to_string(s.modes[1]),
                     ", castering ", std::to_string(s.modes[2]), "\n"});
    }
  }
  return out;
}

// The band of one quantity: (low, high).
struct Band {
  double low, high;
};

Band first_order_band(double value, double sigma) { return {value - 2.0 * sigma, value + 2.0 * sigma}; }

// Figure 3 with bands, from the nominal sweep, the bands of each root's Re and Im per speed,
// and the critical speeds with their bands (NaN where absent).
std::vector<std::string> draw_band_figure(const UncertaintyOptions& options, const std::string& title,
                                          const std::vector<EigenAnalysis>& nominal,
                                          const std::vector<std::array<Band, 8>>& bands, const CriticalSpeeds& speeds,
                                          const std::array<Band, 3>& speed_bands) {
  const std::filesystem::path python = find_python(options.python);
  const std::filesystem::path directory(options.figure);
  create_figure_directory(directory, "eigen --figure");
  const std::string stem = "eigenvalues_uncertainty";
  write_csv(directory / (stem + ".csv"), validation::eigenvalue_table(nominal));
  CsvTable marks = validation::critical_speed_table(speeds);
  marks.rows.push_back({speed_bands[0].low, speed_bands[1].low, speed_bands[2].low});
  marks.rows.push_back({speed_bands[0].high, speed_bands[1].high, speed_bands[2].high});
  write_csv(directory / (stem + "_speeds.csv"), marks);
  CsvTable band_table;
  band_table.header = {"v [m/s]"};
  for (const char* part : {"Re", "Im"})
    for (const char* end : {"low", "high"})
      for (int k = 1; k <= 4; ++k)
        band_table.header.push_back(concat({part, " lambda", std::to_string(k), " ", end, " [1/s]"}));
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    std::vector<double> row{nominal[i].v};
    for (int part = 0; part < 2; ++part) {
      for (int end = 0; end < 2; ++end)
        for (int k = 0; k < 4; ++k) row.push_back(end == 0 ? bands[i][4 * part + k].low : bands[i][4 * part + k].high);
    }
    band_table.rows.push_back(std::move(row));
  }
  write_csv(directory / (stem + "_bands.csv"), band_table);
  const FigureSpec figure{"eigenvalues", stem, title, {stem + ".csv", stem + "_speeds.csv", stem + "_bands.csv"}, ""};
  return draw_figures_into(directory, {figure}, python);
}

}  // namespace

std::string speeds_uncertainty_text(const ParameterSet& bicycle, const UncertaintyOptions& options, OutputFormat format,
                                    bool accept_measured_inertia) {
  if (options.samples) {
    const MonteCarloOptions mc = monte_carlo_options(options, {}, accept_measured_inertia);
    const MonteCarloResult result = uncertainty::monte_carlo(bicycle, mc);
    if (format == OutputFormat::json) return output::to_json_text(output::monte_carlo_json(bicycle, mc, result));
    return monte_carlo_speeds_text(bicycle.name, mc, result);
  }
  const CriticalSpeedUncertainty speeds = uncertainty::critical_speed_uncertainty(bicycle);
  if (format == OutputFormat::json) return output::to_json_text(output::speed_uncertainty_json(bicycle.name, speeds));
  return first_order_speeds_text(bicycle.name, speeds);
}

std::string eigen_uncertainty_text(const ParameterSet& bicycle, const std::vector<double>& speeds,
                                   const UncertaintyOptions& options, OutputFormat format,
                                   bool accept_measured_inertia) {
  const LinearModel model = linear_model(bicycle.values);
  const std::vector<EigenAnalysis> nominal = eigen_sweep(model, speeds, bicycle.values.g);
  const CriticalSpeeds critical = critical_speeds(model, bicycle.values.g);
  std::vector<std::string> figures;
  if (options.samples) {
    const MonteCarloOptions mc = monte_carlo_options(options, speeds, accept_measured_inertia);
    const MonteCarloResult result = uncertainty::monte_carlo(bicycle, mc);
    if (!options.figure.empty()) {
      std::vector<std::array<Band, 8>> bands;
      for (const auto& slots : result.eigenvalues) {
        std::array<Band, 8> row;
        for (std::size_t k = 0; k < 4; ++k) {
          row[k] = {slots[k].real.low, slots[k].real.high};
          row[4 + k] = {slots[k].imag.low, slots[k].imag.high};
        }
        bands.push_back(row);
      }
      const std::array<Band, 3> speed_bands{Band{result.v_d.low, result.v_d.high},
                                            Band{result.v_w.low, result.v_w.high},
                                            Band{result.v_c.low, result.v_c.high}};
      figures = draw_band_figure(
          options, concat({bicycle.name, ": 95 % bands of ", std::to_string(result.accepted), " Monte Carlo sets"}),
          nominal, bands, critical, speed_bands);
    }
    switch (format) {
      case OutputFormat::json: {
        output::Json document = output::monte_carlo_json(bicycle, mc, result);
        if (!options.figure.empty()) document["figures"] = figures;
        return output::to_json_text(document);
      }
      case OutputFormat::csv:
        return monte_carlo_eigen_csv(nominal, result);
      case OutputFormat::text:
        break;
    }
    return monte_carlo_eigen_text(bicycle.name, nominal, mc, result) + figures_text(figures);
  }
  const std::vector<EigenUncertaintyAnalysis> sweep = uncertainty::eigen_uncertainty(bicycle, speeds);
  if (!options.figure.empty()) {
    std::vector<std::array<Band, 8>> bands;
    for (const EigenUncertaintyAnalysis& analysis : sweep) {
      std::array<Band, 8> row;
      for (std::size_t k = 0; k < 4; ++k) {
        row[k] = first_order_band(analysis.pairs[k].value.real(), analysis.pairs[k].sigma_real);
        row[4 + k] = first_order_band(analysis.pairs[k].value.imag(), analysis.pairs[k].sigma_imag);
      }
      bands.push_back(row);
    }
    const CriticalSpeedUncertainty u = uncertainty::critical_speed_uncertainty(bicycle);
    const auto band = [](const std::optional<FirstOrderValue>& x) {
      return x ? first_order_band(x->value, x->sigma) : Band{std::nan(""), std::nan("")};
    };
    figures = draw_band_figure(options, concat({bicycle.name, ": bands of +-2 first-order sigmas"}), nominal, bands,
                               critical, {band(u.v_d), band(u.v_w), band(u.v_c)});
  }
  switch (format) {
    case OutputFormat::json: {
      output::Json document = output::eigen_uncertainty_json(bicycle.name, sweep);
      if (!options.figure.empty()) document["figures"] = figures;
      return output::to_json_text(document);
    }
    case OutputFormat::csv:
      return first_order_eigen_csv(sweep);
    case OutputFormat::text:
      break;
  }
  return first_order_eigen_text(bicycle.name, sweep) + figures_text(figures);
}

}  // namespace whipple::app
