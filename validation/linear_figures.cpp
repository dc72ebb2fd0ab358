#include "whipple/validation/linear_figures.hpp"

#include <cmath>
#include <vector>

#include "whipple/common/concat.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/eigen_analysis.hpp"
#include "whipple/linear/linear_model.hpp"

namespace whipple::validation {

CsvTable eigenvalue_table(const std::vector<EigenAnalysis>& sweep) {
  CsvTable roots;
  roots.header = {"v [m/s]"};
  for (const char* part : {"Re", "Im"}) {
    for (int k = 1; k <= 4; ++k) roots.header.push_back(concat({part, " lambda", std::to_string(k), " [1/s]"}));
  }
  for (int k = 1; k <= 4; ++k)
    roots.header.push_back(concat({"mode", std::to_string(k), " (0 weave 1 capsize 2 castering)"}));
  for (const EigenAnalysis& analysis : sweep) {
    std::vector<double> row{analysis.v};
    for (const Eigenpair& pair : analysis.pairs) row.push_back(pair.value.real());
    for (const Eigenpair& pair : analysis.pairs) row.push_back(pair.value.imag());
    for (const Eigenpair& pair : analysis.pairs) row.push_back(static_cast<double>(pair.mode));
    roots.rows.push_back(std::move(row));
  }
  return roots;
}

CsvTable critical_speed_table(const CriticalSpeeds& speeds) {
  const double nan = std::nan("");
  return {{"v_d [m/s]", "v_w [m/s]", "v_c [m/s]"},
          {{speeds.v_d.value_or(nan), speeds.v_w.value_or(nan), speeds.v_c.value_or(nan)}}};
}

FigureSpec eigenvalue_figure(const std::filesystem::path& directory, const std::string& stem, const std::string& title,
                             const BicycleParameters& bicycle) {
  const LinearModel model = linear_model(bicycle);
  // 0 <= v <= 10 m/s as in Figure 3; 1001 speeds draw the curves smooth, also near v_d.
  std::vector<double> speeds;
  for (int k = 0; k <= 1000; ++k) speeds.push_back(0.01 * k);
  write_csv(directory / (stem + ".csv"), eigenvalue_table(eigen_sweep(model, speeds, bicycle.g)));
  write_csv(directory / (stem + "_speeds.csv"), critical_speed_table(critical_speeds(model, bicycle.g)));
  return {"eigenvalues", stem, title, {stem + ".csv", stem + "_speeds.csv"}, ""};
}

}  // namespace whipple::validation
