#include "eigen_comparison.hpp"

#include "figure_output.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/validation/linear_figures.hpp"

namespace whipple::app {

std::vector<std::string> draw_eigen_comparison(const std::filesystem::path& directory,
                                               const std::vector<ParameterSet>& bicycles,
                                               const std::vector<std::vector<EigenAnalysis>>& sweeps,
                                               const std::filesystem::path& python) {
  create_figure_directory(directory, "eigen --figure");
  FigureSpec figure{"eigenvalues_compare", "eigenvalues_compare", "Figure 3 of several bicycles", {}, ""};
  for (std::size_t b = 0; b < bicycles.size(); ++b) {
    const std::string stem = concat({"eigenvalues_compare_", std::to_string(b + 1)});
    const BicycleParameters& p = bicycles[b].values;
    write_csv(directory / (stem + ".csv"), validation::eigenvalue_table(sweeps[b]));
    write_csv(directory / (stem + "_speeds.csv"),
              validation::critical_speed_table(critical_speeds(linear_model(p), p.g)));
    figure.csv.push_back(stem + ".csv");
    figure.csv.push_back(stem + "_speeds.csv");
    figure.labels.push_back(bicycles[b].name);
  }
  if (bicycles.size() == 1) figure.title = concat({"Figure 3: ", bicycles.front().name});
  return draw_figures_into(directory, {figure}, python);
}

}  // namespace whipple::app
