#include "whipple/animation/animation_page.hpp"

#include <string_view>

#include "page_files.hpp"
#include "whipple/animation/animation_data.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/installation.hpp"

namespace whipple::animation {
namespace {

/// The places in viewer.html where the scripts go, in the order they occur; kRunDataPlace
/// follows them.
constexpr std::string_view kScriptPlaces[] = {"@@THREE_JS@@", "@@ORBIT_CONTROLS_JS@@"};

}  // namespace

std::string viewer_template() {
  const std::filesystem::path viewer = share_directory() / "viewer.html";
  const std::string page = read_whole_file(viewer);
  const std::filesystem::path three = three_directory();
  const std::string fills[] = {read_script(three / "three.min.js"),
                               read_script(three / "examples" / "js" / "controls" / "OrbitControls.js")};
  std::string out;
  out.reserve(page.size() + fills[0].size() + fills[1].size());
  std::size_t at = 0;
  for (std::size_t i = 0; i < std::size(kScriptPlaces); ++i) {
    const std::size_t place = page.find(kScriptPlaces[i], at);
    if (place == std::string::npos)
      throw InputError(concat({"animation page: ", viewer.string(), " has no place ", kScriptPlaces[i], " (after the ",
                               i == 0 ? "start" : kScriptPlaces[i - 1], ")"}));
    out.append(page, at, place - at);
    out += fills[i];
    at = place + kScriptPlaces[i].size();
  }
  if (page.find(kRunDataPlace, at) == std::string::npos)
    throw InputError(concat({"animation page: ", viewer.string(), " has no place ", kRunDataPlace, " (after the ",
                             kScriptPlaces[std::size(kScriptPlaces) - 1], ")"}));
  out.append(page, at, std::string::npos);
  return out;
}

std::string animation_page(const std::string& bicycle, const BicycleParameters& parameters, const SimulationResult& run,
                           const PageOptions& options) {
  std::string page = viewer_template();
  page.replace(page.rfind(kRunDataPlace), kRunDataPlace.size(),
               script_safe_json(animation_data(bicycle, parameters, run, options)));
  return page;
}

void write_animation_page(const std::filesystem::path& path, const std::string& bicycle,
                          const BicycleParameters& parameters, const SimulationResult& run,
                          const PageOptions& options) {
  write_file_atomically(path, animation_page(bicycle, parameters, run, options));
}

}  // namespace whipple::animation
