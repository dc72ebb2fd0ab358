#include "page_files.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>

#include "whipple/common/concat.hpp"
#include "whipple/common/error.hpp"

namespace whipple::animation {

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(concat({"animation page: cannot read ", path.string()}));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(concat({"animation page: cannot read ", path.string()}));
  return text;
}

std::string read_script(const std::filesystem::path& path) {
  std::string text = read_whole_file(path);
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower.find("</script") != std::string::npos)
    throw InputError(concat({"animation page: ", path.string(), " holds \"</script\" and cannot be inlined"}));
  return text;
}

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

}  // namespace whipple::animation
