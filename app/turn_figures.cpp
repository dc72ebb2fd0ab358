#include "turn_figures.hpp"

#include "whipple/common/concat.hpp"
#include "whipple/common/figures.hpp"
#include "whipple/common/number_text.hpp"

namespace whipple::app {

std::vector<std::string> draw_turn_figures(const std::filesystem::path& dir, const std::vector<TurnFamily>& families,
                                           const std::optional<double>& speed, const std::string& bicycle,
                                           const std::filesystem::path& python) {
  const bool hands_free = !speed;
  // Angles in rad, as the command line takes them: a point read off a figure can be given to
  // `whipple turn` as it is.
  CsvTable table{{"family", "phi [rad]", "delta [rad]", hands_free ? "v [m/s]" : "T_delta [N m]", "stable"}, {}};
  for (std::size_t k = 0; k < families.size(); ++k) {
    for (const SteadyTurn& t : families[k].turns) {
      table.rows.push_back(
          {double(k + 1), t.phi, t.delta, hands_free ? t.v : t.T_delta, t.stability.stable ? 1.0 : 0.0});
    }
  }
  const std::string csv = "turn_families.csv";
  write_csv(dir / csv, table);
  const std::string which = hands_free ? "hands-free" : concat({"at v = ", format_short(*speed), " m/s"});
  return draw_figures(dir,
                      {{"turn_plane", "turn_families", concat({"Steady turns ", which, ": ", bicycle}), {csv}, ""},
                       {"turn_curve",
                        hands_free ? "turn_speeds" : "turn_torques",
                        hands_free ? concat({"Speed of hands-free turns: ", bicycle})
                                   : concat({"Steer torque of turns ", which, ": ", bicycle}),
                        {csv},
                        ""}},
                      python);
}

}  // namespace whipple::app
