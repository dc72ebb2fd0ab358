#include "whipple/animation/explorer_page.hpp"

#include <sstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "page_files.hpp"
#include "whipple/animation/animation_page.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/installation.hpp"
#include "whipple/core/parameters_json.hpp"

namespace whipple::animation {
namespace {

/// The places in explorer.html, in the order they occur: the module, the bicycle (its JSON
/// document, core/parameters_json.hpp) and the animation page's template (a JSON string).
constexpr std::string_view kExplorerPlaces[] = {"@@EXPLORER_MODULE_JS@@", "@@BICYCLE@@", "@@VIEWER_TEMPLATE@@"};

}  // namespace

std::string explorer_page(const ParameterSet& bicycle) {
  const std::filesystem::path explorer = share_directory() / "explorer.html";
  const std::string page = read_whole_file(explorer);
  std::ostringstream bicycle_json;
  write_parameters_json(bicycle_json, bicycle);
  const std::string fills[] = {read_script(share_directory() / "whipple_explorer.js"),
                               script_safe_json(bicycle_json.str()),
                               script_safe_json(nlohmann::json(viewer_template()).dump())};
  std::string out;
  std::size_t at = 0;
  for (std::size_t i = 0; i < std::size(kExplorerPlaces); ++i) {
    const std::size_t place = page.find(kExplorerPlaces[i], at);
    if (place == std::string::npos)
      throw InputError(concat({"explorer page: ", explorer.string(), " has no place ", kExplorerPlaces[i],
                               " (after the ", i == 0 ? "start" : kExplorerPlaces[i - 1], ")"}));
    out.append(page, at, place - at);
    out += fills[i];
    at = place + kExplorerPlaces[i].size();
  }
  out.append(page, at, std::string::npos);
  return out;
}

void write_explorer_page(const std::filesystem::path& path, const ParameterSet& bicycle) {
  write_file_atomically(path, explorer_page(bicycle));
}

}  // namespace whipple::animation
