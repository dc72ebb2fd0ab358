#include "stability_map_command.hpp"

#include <cmath>
#include <filesystem>
#include <string_view>
#include <system_error>

#include "bicycle_loading.hpp"
#include "bicycle_model.hpp"
#include "text_format.hpp"
#include "turn_output.hpp"
#include "usage_error.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/common/number_text.hpp"
#include "whipple/common/value_range.hpp"
#include "whipple/linear/critical_speeds.hpp"
#include "whipple/linear/linear_model.hpp"
#include "whipple/nonlinear/model_errors.hpp"
#include "whipple/output/stability_map_json.hpp"

namespace whipple::app {
namespace {

/// The options by the library's names of the fields they set (StabilityMapOptions::validate).
constexpr OptionName kMapOptionNames[] = {{"speed", "--speed"}, {"lean", "--lean"}};

/// A:B:S as the axis {A, B, S}, the numbers as given (so that whipple.stability_map's
/// (A, B, S) gives the same grid), after parse_value_range's checks of the text.
MapAxis axis_of(const std::string& text, const char* option) {
  try {
    parse_value_range(text);
  } catch (const ValueRangeError& error) {
    throw UsageError(concat({"turns ", option, ": ", error.what()}));
  }
  const std::size_t first = text.find(':'), second = text.find(':', first + 1);
  const std::string_view view(text);
  return {*whipple::parse_number(view.substr(0, first)),
          *whipple::parse_number(view.substr(first + 1, second - first - 1)),
          *whipple::parse_number(view.substr(second + 1))};
}

StabilityMapOptions map_options(const TurnsOptions& options) {
  if (options.hands_free || options.step || options.max_speed) {
    const char* option = options.hands_free ? "--hands-free" : options.step ? "--step" : "--max-speed";
    throw UsageError(concat({"turns ", option, ": belongs to the families, not to --stability-map"}));
  }
  StabilityMapOptions map;
  map.held = options.held;
  if (options.speed) map.speed = axis_of(*options.speed, "--speed");
  if (options.lean) map.lean = axis_of(*options.lean, "--lean");
  try {
    map.validate();
  } catch (const TurnRequestError& error) {
    throw_usage_error("turns", error, kMapOptionNames);
  }
  return map;
}

CsvTable grid_csv(const StabilityMap& map) {
  CsvTable table{{"v [m/s]", "phi [rad]", "turn", "delta [rad]", "T_delta [N m]", "radius [m]", "largest_re [1/s]",
                  "stable", "deciding_complex"},
                 {}};
  for (const MapNode& n : map.grid) {
    const double nan = std::nan("");
    table.rows.push_back({n.v, n.phi, n.turn ? 1.0 : 0.0, n.turn ? n.turn->delta : nan, n.turn ? n.turn->T_delta : nan,
                          n.turn ? n.turn->radius : nan, n.turn ? n.largest_real : nan,
                          n.turn && n.held.stable ? 1.0 : 0.0, n.deciding_complex ? 1.0 : 0.0});
  }
  return table;
}

/// The figure's code of a meeting point's kind (boundaries_csv).
double meeting_code(const MeetingPoint& m) {
  if (m.kind == "hopf-hopf") return 4.0;
  if (m.kind == "double-zero") return 5.0;
  return 2.0;  // hopf-real
}

/// Every boundary's points (kind 0: hopf, 1: real), the meeting points (kind 2: hopf-real,
/// 4: hopf-hopf, 5: double-zero) and the largest stable lean (kind 3), for the figure.
CsvTable boundaries_csv(const StabilityMap& map) {
  CsvTable table{{"curve", "kind", "v [m/s]", "phi [rad]"}, {}};
  for (std::size_t k = 0; k < map.boundaries.size(); ++k) {
    const double kind = map.boundaries[k].kind == BoundaryKind::hopf ? 0.0 : 1.0;
    for (const BoundaryPoint& p : map.boundaries[k].points) table.rows.push_back({double(k), kind, p.v, p.phi});
  }
  for (const MeetingPoint& m : map.meeting_points)
    table.rows.push_back({-1.0, meeting_code(m), m.point.v, m.point.phi});
  if (map.largest_stable_lean)
    table.rows.push_back({-1.0, 3.0, map.largest_stable_lean->v, map.largest_stable_lean->phi});
  return table;
}

std::vector<std::string> draw_map_figure(const std::filesystem::path& dir, const StabilityMap& map,
                                         const ParameterSet& bicycle, const std::filesystem::path& python) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw OutputError(concat({"turns --figures: cannot create ", dir.string(), ": ", error.message()}));
  const CriticalSpeeds speeds = critical_speeds(linear_model(bicycle.values), bicycle.values.g);
  const double nan = std::nan("");
  const std::string held = output::held_name(map.options.held);
  const std::string stem = concat({"turn_stability_", held});
  write_csv(dir / concat({stem, "_grid.csv"}), grid_csv(map));
  write_csv(dir / concat({stem, "_boundaries.csv"}), boundaries_csv(map));
  write_csv(dir / concat({stem, "_speeds.csv"}),
            {{"v_w [m/s]", "v_c [m/s]"}, {{speeds.v_w.value_or(nan), speeds.v_c.value_or(nan)}}});
  const std::string title = concat({"Stability of the turns through upright, ",
                                    held == "speed" ? "speed" : "steer torque", " held: ", bicycle.name});
  return draw_figures(dir,
                      {{"turn_stability_map",
                        stem,
                        title,
                        {concat({stem, "_grid.csv"}), concat({stem, "_boundaries.csv"}), concat({stem, "_speeds.csv"})},
                        ""}},
                      python);
}

std::string point_text(const BoundaryPoint& p) {
  return concat({"v ", text_number(p.v), " m/s, lean ", text_number(p.phi), " rad, steer ", text_number(p.delta),
                 " rad, T_delta ", text_number(p.T_delta), " N m, radius ", text_number(p.radius), " m"});
}

std::string map_text(const std::string& bicycle, const StabilityMap& map, const std::vector<std::string>& figures) {
  const StabilityMapOptions& o = map.options;
  std::string out = concat({"bicycle: ", bicycle, "\nstability map of the turns through upright, ",
                            o.held == HeldQuantity::speed ? "the speed held" : "the steer torque held", "\n"});
  int turns = 0, stable = 0;
  for (const MapNode& n : map.grid) turns += n.turn ? 1 : 0, stable += n.turn && n.held.stable ? 1 : 0;
  out += concat({"grid: speed ", text_number(o.speed.min), " to ", text_number(o.speed.max), " m/s by ",
                 text_number(o.speed.step), ", lean ", text_number(o.lean.min), " to ", text_number(o.lean.max),
                 " rad by ", text_number(o.lean.step), ": ", std::to_string(map.grid.size()), " points, ",
                 std::to_string(turns), " with a turn, ", std::to_string(stable), " stable\n"});
  for (std::size_t k = 0; k < map.boundaries.size(); ++k) {
    const Boundary& b = map.boundaries[k];
    out += concat({"boundary ", std::to_string(k + 1), " (", b.kind == BoundaryKind::hopf ? "hopf" : "real",
                   "): ", std::to_string(b.points.size()), " points\n  from ", point_text(b.points.front()),
                   "\n  to   ", point_text(b.points.back()), "\n"});
  }
  for (const MeetingPoint& m : map.meeting_points)
    out += concat({"meeting point (", m.kind, "): ", point_text(m.point), "\n"});
  out += map.largest_stable_lean ? concat({"largest stable lean: ", point_text(*map.largest_stable_lean), "\n"})
                                 : std::string("largest stable lean: none on a boundary of the map\n");
  if (!figures.empty()) {
    out += "figures:";
    for (const std::string& figure : figures) out += concat({" ", figure});
    out += "\n";
  }
  return out;
}

}  // namespace

std::string stability_map_command(const TurnsOptions& options) {
  const StabilityMapOptions map_options_ = map_options(options);
  const ParameterSet bicycle = load_command_bicycle(options.bicycle, options.accept_measured_inertia);
  const WhippleModel model = nonlinear_model(bicycle);
  const std::filesystem::path python = options.figures.empty() ? std::filesystem::path() : find_python(options.python);
  const StabilityMap map = [&] {
    try {
      return stability_map(model, map_options_);
    } catch (const NonlinearModelError& error) {
      throw NonlinearModelError(concat({bicycle.name, ": ", error.what()}));
    }
  }();
  if (!options.csv.empty()) write_csv(options.csv, grid_csv(map));
  const std::vector<std::string> figures =
      options.figures.empty() ? std::vector<std::string>{} : draw_map_figure(options.figures, map, bicycle, python);
  return options.format == OutputFormat::json
             ? output::to_json_text(output::stability_map_json(bicycle.name, map, figures))
             : map_text(bicycle.name, map, figures);
}

}  // namespace whipple::app
