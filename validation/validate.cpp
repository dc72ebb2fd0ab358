#include "validation/validate.hpp"

#include <sstream>
#include <utility>
#include <vector>

#include "core/builtin_bicycles.hpp"
#include "core/parameters_text.hpp"
#include "validation/atomic_file.hpp"
#include "validation/build_info.hpp"
#include "validation/concat.hpp"
#include "validation/figures.hpp"
#include "validation/linear_checks.hpp"
#include "validation/linear_figures.hpp"
#include "validation/paper_values.hpp"
#include "validation/report_json.hpp"
#include "validation/report_markdown.hpp"

namespace whipple::validation {
namespace {

void append(std::vector<Section>& to, std::vector<Section> sections) {
  for (Section& s : sections) to.push_back(std::move(s));
}

std::string parameters_text(const ParameterSet& bicycle) {
  std::ostringstream out;
  write_parameters_text(out, bicycle);
  return out.str();
}

}  // namespace

Report validate(const ValidateOptions& options) {
  const auto progress = [&](const std::string& step) {
    if (options.progress) options.progress(step);
  };
  std::error_code error;
  std::filesystem::create_directories(options.output_dir, error);
  if (error) throw OutputError(concat({"cannot create the output folder ", options.output_dir.string(), ": ", error.message()}));
  Report report;
  report.whipple_version = whipple_version();
  report.commit = source_commit();
  report.date = utc_now();
  const ParameterSet benchmark = benchmark_bicycle();
  const ParameterSet simplified = simplified_benchmark_bicycle();
  report.parameters = {{"benchmark (Table 1)", parameters_text(benchmark)},
                       {"simplified benchmark (supplementary section 5)", parameters_text(simplified)}};

  progress(concat({"reading the paper's values from ", options.reference_dir.string()}));
  const PaperValues paper = read_paper_values(options.reference_dir);
  progress("linear model: (6.1)-(6.4), simplified matrices, Table 2 (a)(b)(c), Tables 3 and 4, symmetry");
  append(report.sections, matrix_sections(paper));
  append(report.sections, eigenvalue_sections(paper));
  report.sections.push_back(symmetry_section());

  progress("Figure 3 data: eigenvalues for 0 <= v <= 10 m/s, both bicycles");
  std::vector<FigureSpec> figures{
      eigenvalue_figure(options.output_dir, "figure3_benchmark", "Figure 3 redrawn: benchmark bicycle (Table 1)",
                        benchmark.values),
      eigenvalue_figure(options.output_dir, "figure3_simplified",
                        "Figure 3 for the simplified benchmark (supplementary section 5)", simplified.values)};

  progress("drawing the figures (matplotlib)");
  report.figures = draw_figures(options.output_dir, figures);

  progress("writing report.md and report.json");
  write_file_atomically(options.output_dir / "report.json", report_json(report));
  write_file_atomically(options.output_dir / "report.md", report_markdown(report));
  return report;
}

}  // namespace whipple::validation
