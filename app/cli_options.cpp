#include "cli_options.hpp"

#include <charconv>

#include "speed_list.hpp"
#include "usage_error.hpp"

namespace whipple::app {

const CLI::Validator kFinite(
    [](std::string& text) {
      try {
        parse_number(text, "value");
      } catch (const UsageError&) {
        return "'" + text + "' is not a finite number";
      }
      return std::string();
    },
    "FINITE");

void add_bicycle_option(CLI::App* command, std::string& bicycle, bool& accept_measured_inertia) {
  command
      ->add_option(
          "--bicycle", bicycle,
          "'benchmark' (Table 1), 'simplified' (supplementary section 5), a measured bicycle of whipple's data "
          "by name (Fisher, Browser, ...: case as in data/bicycles), or a .json or .txt parameter file")
      ->default_val("benchmark");
  command->add_flag("--accept-measured-inertia", accept_measured_inertia,
                    "load a measured bicycle whose inertias break the triangle inequality, with a warning");
}

void add_uncertainty_options(CLI::App* command, UncertaintyOptions& options, bool with_figure) {
  auto* first_order = command->add_flag("--uncertainty", options.first_order,
                                        "add first-order standard uncertainties from the parameters' (+/- in files)");
  auto* samples =
      command
          ->add_option_function<long>(
              "--samples", [&options](long n) { options.samples = n; },
              "Monte Carlo instead: N Gaussian parameter sets; mean, standard deviation, 2.5 and 97.5 % quantiles")
          ->check(CLI::Range(2L, 100000000L));
  first_order->excludes(samples);
  command
      ->add_option_function<std::string>(
          "--seed",
          [&options](const std::string& text) {
            const char* end = text.data() + text.size();
            const auto [stop, error] = std::from_chars(text.data(), end, options.seed);  // no sign, no wrap
            if (error != std::errc() || stop != end)
              throw UsageError("--seed: '" + text + "' is not an integer in [0, 18446744073709551615]");
          },
          "the Monte Carlo draws' seed, an integer in [0, 2^64 - 1] (default 1)")
      ->needs(samples);
  command
      ->add_option("--threads", options.threads,
                   "Monte Carlo threads (default: one per core; the result does not depend on it)")
      ->needs(samples)
      ->check(CLI::Range(1, 1024));
  if (!with_figure) return;
  add_figure_option(
      command, options.figure, options.python,
      "draw Figure 3 into DIR, with the uncertainty bands or of each bicycle of B1,B2,... (PNG, SVG, CSV)");
}

CLI::Option* add_speed_options(CLI::App* command, std::vector<double>& speeds) {
  auto* speed = command
                    ->add_option_function<double>(
                        "--speed", [&speeds](double v) { speeds = {v}; }, "forward speed v [m/s]")
                    ->check(kFinite);
  auto* range = command->add_option_function<std::string>(
      "--speeds", [&speeds](const std::string& text) { speeds = parse_speed_range(text); }, "START:STOP:STEP [m/s]");
  speed->excludes(range);
  return speed;
}

CLI::Option* add_figure_option(CLI::App* command, std::string& figure, std::string& python, const std::string& help) {
  auto* option = command->add_option("--figure", figure, help)->check([](const std::string& text) {
    return text.empty() ? "DIR is empty" : "";
  });
  command->add_option("--python", python, "the Python that draws the figure (as for validate)")->needs(option);
  return option;
}

void add_format_flags(CLI::App* command, OutputFormat& format, bool with_csv) {
  auto* json = command->add_flag_callback(
      "--json", [&format] { format = OutputFormat::json; }, "print JSON");
  if (with_csv) {
    auto* csv = command->add_flag_callback(
        "--csv", [&format] { format = OutputFormat::csv; }, "print CSV, one row per speed");
    json->excludes(csv);
  }
}

}  // namespace whipple::app
