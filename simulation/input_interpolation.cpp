// A column of an input table as an input function: linear interpolation in time.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "whipple/common/concat.hpp"
#include "whipple/simulation/input_table.hpp"

namespace whipple {

namespace {

struct Samples {
  std::vector<double> t;
  std::vector<double> value;
};

/// v0 + (v1 - v0) w between rows i and i + 1, w = (t - t_i) / (t_{i+1} - t_i), and a row's own
/// value at its time and between two equal values (so a constant column is that constant, bit
/// for bit, its sign of zero included).
double interpolate(const Samples& s, double t) {
  if (!(t > s.t.front())) return s.value.front();  // before the first row (and NaN)
  if (t >= s.t.back()) return s.value.back();
  // The row i with t_i <= t < t_{i+1}: at a row's own time, that row's value.
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(s.t.begin(), s.t.end(), t) - s.t.begin()) - 1;
  const double v0 = s.value[i], v1 = s.value[i + 1];
  if (t == s.t[i] || v0 == v1) return v0;
  return v0 + (v1 - v0) * ((t - s.t[i]) / (s.t[i + 1] - s.t[i]));
}

}  // namespace

InputFunction interpolated_input(const InputTable& table, InputColumn column) {
  const std::string name(kInputColumnNames[column]);
  if (!table.has(column)) throw InputTableError(concat({"input table: no ", name, " column"}));
  if (table.values[column].size() != table.t.size())
    throw InputTableError(concat({"input table: ", std::to_string(table.values[column].size()), " values of ", name,
                                  " for ", std::to_string(table.t.size()), " times"}));
  for (std::size_t i = 0; i < table.t.size(); ++i) {
    if (!std::isfinite(table.t[i]) || !std::isfinite(table.values[column][i]))
      throw InputTableError(concat({"input table: row ", std::to_string(i + 1), " is not finite"}));
    if (i > 0 && !(table.t[i] > table.t[i - 1]))
      throw InputTableError(
          concat({"input table: the times are not strictly increasing at row ", std::to_string(i + 1)}));
  }
  auto samples = std::make_shared<const Samples>(Samples{table.t, table.values[column]});
  return [samples = std::move(samples)](double t, const Vector8<double>&, const Vector8<double>&) {
    return interpolate(*samples, t);
  };
}

}  // namespace whipple
