#include "whipple/animation/animation_page.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <string_view>

#include "whipple/animation/animation_data.hpp"
#include "whipple/common/atomic_file.hpp"
#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"
#include "whipple/common/installation.hpp"

namespace whipple::animation {
namespace {

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(concat({"animation page: cannot read ", path.string()}));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(concat({"animation page: cannot read ", path.string()}));
  return text;
}

/// A script to inline in a <script> element, which would end at a "</script" inside it.
std::string read_script(const std::filesystem::path& path) {
  std::string text = read_whole_file(path);
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos)
    throw InputError(concat({"animation page: ", path.string(), " holds \"</script\" and cannot be inlined"}));
  return text;
}

/// JSON inside a <script> element: '<' only occurs in its strings, where \u003c spells it, so
/// that no "</script" or "<!--" of a bicycle's name ends or changes the element.
std::string script_safe_json(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

/// The places in viewer.html where the scripts and the data go, in the order they occur.
constexpr std::string_view kPlaces[] = {"@@THREE_JS@@", "@@ORBIT_CONTROLS_JS@@", "@@RUN_DATA@@"};

}  // namespace

std::string animation_page(const std::string& bicycle, const BicycleParameters& parameters, const SimulationResult& run,
                           const PageOptions& options) {
  const std::string data = script_safe_json(animation_data(bicycle, parameters, run, options));
  const std::filesystem::path viewer = share_directory() / "viewer.html";
  const std::string page = read_whole_file(viewer);
  const std::filesystem::path three = three_directory();
  const std::string fills[] = {read_script(three / "three.min.js"),
                               read_script(three / "examples" / "js" / "controls" / "OrbitControls.js"), data};
  std::string out;
  out.reserve(page.size() + fills[0].size() + fills[1].size() + fills[2].size());
  std::size_t at = 0;
  for (std::size_t i = 0; i < std::size(kPlaces); ++i) {
    const std::size_t place = page.find(kPlaces[i], at);
    if (place == std::string::npos)
      throw InputError(concat({"animation page: ", viewer.string(), " has no place ", kPlaces[i], " (after the ",
                               i == 0 ? "start" : kPlaces[i - 1], ")"}));
    out.append(page, at, place - at);
    out += fills[i];
    at = place + kPlaces[i].size();
  }
  out.append(page, at, std::string::npos);
  return out;
}

void write_animation_page(const std::filesystem::path& path, const std::string& bicycle,
                          const BicycleParameters& parameters, const SimulationResult& run,
                          const PageOptions& options) {
  write_file_atomically(path, animation_page(bicycle, parameters, run, options));
}

}  // namespace whipple::animation
