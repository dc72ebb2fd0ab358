#include "whipple/validation/validate.hpp"

#include <sstream>
#include <utility>
#include <vector>

#include "linear_checks.hpp"
#include "linearization_checks.hpp"
#include "nonlinear_checks.hpp"
#include "nonlinear_figures.hpp"
#include "whipple/animation/animation_page.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/build_info.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/core/builtin_bicycles.hpp"
#include "whipple/core/parameters_text.hpp"
#include "whipple/validation/linear_figures.hpp"
#include "whipple/validation/paper_values.hpp"
#include "whipple/validation/report_json.hpp"
#include "whipple/validation/report_markdown.hpp"

namespace whipple::validation {
namespace {

constexpr const char* kAnimationPage = "figure4.html";

void append(std::vector<Section>& to, std::vector<Section> sections) {
  for (Section& s : sections) to.push_back(std::move(s));
}

std::string parameters_text(const ParameterSet& bicycle) {
  std::ostringstream out;
  write_parameters_text(out, bicycle);
  return out.str();
}

/// The section 8 run's page (docs/animation.md), an optional output: where three.js or the
/// viewer cannot be read (an InputError of animation_page) the report says why and validate
/// goes on, with no page of an earlier run left beside the new report. A page that cannot be
/// written (OutputError) is an error, as for every other file of the report.
void write_section8_page(const std::filesystem::path& directory, const ParameterSet& bicycle,
                         const SimulationResult& run, Report& report) {
  const std::filesystem::path path = directory / kAnimationPage;
  try {
    animation::write_animation_page(path, bicycle.name, bicycle.values, run);
    report.animation_page = kAnimationPage;
  } catch (const OutputError&) {
    throw;
  } catch (const InputError& error) {
    report.animation_page_missing = error.what();
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
}

}  // namespace

Report validate(const ValidateOptions& options) {
  const auto progress = [&](const std::string& step) {
    if (options.progress) options.progress(step);
  };
  std::error_code error;
  std::filesystem::create_directories(options.output_dir, error);
  if (error)
    throw OutputError(concat({"cannot create the output folder ", options.output_dir.string(), ": ", error.message()}));
  Report report;
  report.whipple_version = whipple_version();
  report.commit = source_commit();
  report.date = utc_now();
  const ParameterSet benchmark = benchmark_bicycle();
  const ParameterSet simplified = simplified_benchmark_bicycle();
  report.parameters = {{"benchmark (Table 1)", parameters_text(benchmark)},
                       {"simplified benchmark (supplementary section 5)", parameters_text(simplified)}};

  const std::filesystem::path reference_dir =
      options.reference_dir.empty() ? data_directory() / "reference" : options.reference_dir;
  progress(concat({"reading the paper's values from ", reference_dir.string()}));
  const PaperValues paper = read_paper_values(reference_dir);
  progress("linear model: (6.1)-(6.4), simplified matrices, Table 2 (a)(b)(c), Tables 3 and 4, symmetry");
  report.notes.push_back(
      "Values the paper prints to 14 decimals: threshold 13 digits. The paper's rounding is 5e-15 and it says results "
      "'may differ from the fifteenth digit on' through floating-point arithmetic (supplementary section 5); one more "
      "digit is left for whipple's own rounding.");
  append(report.sections, matrix_sections(paper));
  append(report.sections, eigenvalue_sections(paper));
  report.sections.push_back(symmetry_section());

  progress("numerical linearization of the nonlinear model (finite differences, automatic differentiation)");
  append(report.sections, linearization_sections(paper));
  progress("nonlinear runs (IDA): section 8, phi_dot(0) ten times smaller, mirrored, upright");
  const NonlinearRuns runs = run_nonlinear(paper.section8);
  append(report.sections, nonlinear_sections(paper.section8, runs));
  report.notes.push_back(
      concat({"Nonlinear runs at the simulator's defaults: IDA rtol ", format_short(SimulationOptions{}.rtol),
              ", atol ", format_short(SimulationOptions{}.atol), ", output every ",
              format_short(SimulationOptions{}.output_step), " s."}));

  progress("Figure 3 data: eigenvalues for 0 <= v <= 10 m/s, both bicycles");
  std::vector<FigureSpec> figures{
      eigenvalue_figure(options.output_dir, "figure3_benchmark", "Figure 3 redrawn: benchmark bicycle (Table 1)",
                        benchmark.values),
      eigenvalue_figure(options.output_dir, "figure3_simplified",
                        "Figure 3 for the simplified benchmark (supplementary section 5)", simplified.values)};

  for (FigureSpec& f : section8_figures(options.output_dir, runs.section8, paper.section8.v))
    figures.push_back(std::move(f));

  progress("drawing the figures (matplotlib)");
  report.figures = draw_figures(options.output_dir, figures, find_python(options.python));

  progress(concat({"the section 8 run's animation page: ", kAnimationPage}));
  write_section8_page(options.output_dir, benchmark, runs.section8, report);

  progress("writing report.md and report.json");
  write_file_atomically(options.output_dir / "report.json", report_json(report));
  write_file_atomically(options.output_dir / "report.md", report_markdown(report));
  return report;
}

}  // namespace whipple::validation
